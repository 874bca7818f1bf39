#pragma once
// The product controller's ground-speed estimate: a complementary filter of the longitudinal
// accelerometer's integral and the wheel speed. Each sample the estimate moves by the accelerometer's
// velocity increment (fast, but drifting) and is pulled toward the wheels' ground speed at the
// crossover rate (slow, but without drift). A wheel is trusted less the faster it accelerates
// relative to the vehicle: a wheel that spins up on ice or in the air accelerates at its torque over
// its own inertia, far faster than the loaded vehicle can, so its speed stops pulling the estimate and
// the accelerometer carries it alone until the wheel grips again.

#include <array>

namespace ridersim::control {

struct GroundSpeedEstimate {
  double speed = 0;     ///< v_hat [m/s]
  double position = 0;  ///< x_hat = ∫ v_hat dt [m]
};

/// One wheel's ground speed R·omega and its acceleration relative to the vehicle, this sample.
struct WheelMotion {
  double groundSpeed = 0;           ///< R·(absolute wheel speed) [m/s]
  double relativeAcceleration = 0;  ///< R·omega' - a (vehicle acceleration a) [m/s²]
};

/// The weight of a wheel's speed in the estimate, in [0, 1]: 1 at no relative acceleration, 0 from
/// `trustAcceleration` [m/s²].
double wheelTrust(double relativeAcceleration, double trustAcceleration);

/// The estimate after one sample of `dt` [s]: `velocityIncrement` [m/s] is the accelerometer's, over
/// the sample; `crossover` [1/s].
GroundSpeedEstimate nextGroundSpeed(const GroundSpeedEstimate& previous, double velocityIncrement,
                                    const std::array<WheelMotion, 2>& wheels, double crossover,
                                    double trustAcceleration, double dt);

}  // namespace ridersim::control

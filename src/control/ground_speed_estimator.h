#pragma once
// The product controller's ground-speed estimate: a complementary filter of the longitudinal
// accelerometer's integral and the wheel speed. Each sample the estimate moves by the accelerometer's
// velocity increment (fast, but drifting) and is pulled toward the wheels' ground speed at the
// crossover rate (slow, but without drift). A wheel is trusted less the faster it accelerates
// relative to the vehicle: a wheel that spins up on ice or in the air accelerates at its torque over
// its own inertia, far faster than the loaded vehicle can, so its speed stops pulling the estimate and
// the accelerometer carries it alone until the wheel grips again.
//
// A tyre passes a longitudinal force only by slipping: a wheel driven forward turns faster than it
// rolls over the ground. Below the crossover the plain filter follows the wheel, slip included, and
// the balance law's speed gain then feeds the slip back positively (README of this folder, "Ground
// speed and the tyre's slip"). So each wheel's reading is taken less the slip its tyre needs for the
// force the motor puts through it (tyreSlipVelocity): what is left is the speed over the ground.

#include <array>

namespace ridersim::control {

struct GroundSpeedEstimate {
  double speed = 0;     ///< v_hat [m/s]
  double position = 0;  ///< x_hat = ∫ v_hat dt [m]
};

/// One wheel's ground speed and its acceleration relative to the vehicle, this sample.
struct WheelMotion {
  double groundSpeed = 0;           ///< R·(absolute wheel speed), less the tyre's slip velocity if modelled [m/s]
  double relativeAcceleration = 0;  ///< R·omega' - a (vehicle acceleration a) [m/s²]
};

/// The slip velocity R·omega - V [m/s] at which a tyre of longitudinal slip stiffness `slipStiffness`
/// (C_kappa [N], force per unit of slip kappa = (R·omega - V)/|V|) rolling at V = `speed` [m/s] passes
/// the force `force` [N], in steady rolling: kappa = F/C_kappa, the linear range of the brush
/// (Pacejka, Tire and Vehicle Dynamics, 3rd ed., 3.2), so v_s = F·|V|/C_kappa. Its relaxation (the
/// slip leading the force by sigma·F'/C_kappa) is left out: the estimator would need the tyre's
/// relaxation length, and a wrong one costs more than none (README of this folder). 0 when
/// `slipStiffness` is 0: no model, the wheel read as it turns.
double tyreSlipVelocity(double force, double speed, double slipStiffness);

/// The force [N] a wheel's tyre passes forward to the ground: the drive torque [N·m] held over the
/// last sample less what spun the wheel up (`spinInertia` [kg·m²] times its angular acceleration
/// [rad/s²]), over the rolling radius [m].
double tyreForce(double torque, double spinInertia, double angularAcceleration, double radius);

/// The weight of a wheel's speed in the estimate, in [0, 1]: 1 at no relative acceleration, 0 from
/// `trustAcceleration` [m/s²].
double wheelTrust(double relativeAcceleration, double trustAcceleration);

/// The estimate after one sample of `dt` [s]: `velocityIncrement` [m/s] is the accelerometer's, over
/// the sample; `crossover` [1/s].
GroundSpeedEstimate nextGroundSpeed(const GroundSpeedEstimate& previous, double velocityIncrement,
                                    const std::array<WheelMotion, 2>& wheels, double crossover,
                                    double trustAcceleration, double dt);

}  // namespace ridersim::control

#pragma once
// The paper's state feedback C = -G·(z - z_ref) (section V, eq. 20) as a 1 kHz sampled controller with
// zero-order hold, for the model tests. (The project's BalanceController lives in src/control; this one
// is deliberately minimal and independent of it.)
//
// z = [theta, phi, theta', phi'] from the sensors: theta = IMU pitch, theta' = IMU pitch rate,
// phi = absolute wheel angle = mean encoder wheel angle (relative to the chassis) + theta, likewise
// phi'. The reference follows a forward speed set-point v_ref(t): phi_ref' = v_ref/R, phi_ref its
// integral, theta_ref = theta_ref' = 0. C is the total torque at the wheels; each motor gets C/(2N).

#include <array>
#include <functional>

#include "core/simbody.h"
#include "vehicle/vehicle_model.h"

namespace ridersim::testing {

/// The gains the paper prints (section V) for its poles -5 ± 1.02i, -10 ± 2.03i.
inline constexpr std::array<double, 4> kPaperGains = {-6423, -709, -2215, -409};

/// A speed set-point for these tests: v_ref(t) [m/s] and its integral [m].
struct SpeedRamp {
  std::function<double(double)> speed = [](double) { return 0.0; };
  std::function<double(double)> distance = [](double) { return 0.0; };
};

/// 0 until `start`, then rising at `acceleration` until `speed` (the paper's Fig. 9 set-point as a ramp).
inline SpeedRamp rampSetpoint(double start, double acceleration, double speed) {
  const double end = start + speed / acceleration;
  SpeedRamp s;
  s.speed = [=](double t) { return t < start ? 0.0 : t < end ? acceleration * (t - start) : speed; };
  s.distance = [=](double t) {
    if (t < start) return 0.0;
    if (t < end) return 0.5 * acceleration * (t - start) * (t - start);
    return 0.5 * acceleration * (end - start) * (end - start) + speed * (t - end);
  };
  return s;
}

/// C = -G·(z - z_ref) [N·m at the wheels, both together].
inline double paperTorque(const std::array<double, 4>& z, const std::array<double, 4>& zRef) {
  double c = 0;
  for (int k = 0; k < 4; ++k) c -= kPaperGains[k] * (z[k] - zRef[k]);
  return c;
}

inline std::array<double, 4> referenceState(const SpeedRamp& setpoint, double radius, double t) {
  return {0.0, setpoint.distance(t) / radius, 0.0, setpoint.speed(t) / radius};
}

class PaperFeedback : public SimTK::PeriodicEventHandler {
 public:
  PaperFeedback(const vehicle::VehicleModel& vehicle, SpeedRamp setpoint, double period)
      : SimTK::PeriodicEventHandler(period), vehicle_(vehicle), setpoint_(std::move(setpoint)) {}

  /// Samples the sensors and sets both motor commands (also usable for the first sample at t = 0).
  void apply(SimTK::State& s) const {
    vehicle_.chassis().getMatterSubsystem().getSystem().realize(s, SimTK::Stage::Velocity);
    const vehicle::VehicleSensors& sensors = vehicle_.sensors();
    const vehicle::ImuReading imu = sensors.imu(s);
    const vehicle::EncoderReading left = sensors.encoder(s, Side::Left), right = sensors.encoder(s, Side::Right);
    const std::array<double, 4> z = {imu.pitch, (left.wheelAngle + right.wheelAngle) / 2 + imu.pitch,
                                     imu.pitchRate, (left.wheelSpeed + right.wheelSpeed) / 2 + imu.pitchRate};
    const double c = paperTorque(z, referenceState(setpoint_, vehicle_.spec().wheel.radius, s.getTime()));
    for (Side side : kBothSides) vehicle_.motors().setCommand(s, side, c / (2 * vehicle_.gearRatio()));
  }

  void handleEvent(SimTK::State& s, SimTK::Real, bool&) const override { apply(s); }

 private:
  const vehicle::VehicleModel& vehicle_;
  SpeedRamp setpoint_;
};

}  // namespace ridersim::testing

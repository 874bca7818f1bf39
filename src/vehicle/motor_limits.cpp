#include "vehicle/motor_limits.h"

#include <algorithm>
#include <cmath>

namespace ridersim::vehicle {

MotorOutput limitMotorTorque(const MotorSpec& motor, double commanded, double shaftSpeed) {
  MotorOutput out;
  out.commanded = commanded;
  out.applied = std::clamp(commanded, -motor.peakTorque, motor.peakTorque);
  out.torqueLimited = std::abs(commanded) > motor.peakTorque;

  if (out.applied * shaftSpeed > 0) {
    const double headroom = (motor.ratedSpeed - std::abs(shaftSpeed)) / motor.speedLimitTaper;
    const double limit = motor.peakTorque * std::clamp(headroom, 0.0, 1.0);
    if (std::abs(out.applied) > limit) {
      out.applied = std::copysign(limit, out.applied);
      out.speedLimited = true;
    }
  }
  return out;
}

}  // namespace ridersim::vehicle

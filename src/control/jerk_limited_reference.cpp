#include "control/jerk_limited_reference.h"

#include <algorithm>
#include <cmath>

namespace ridersim::control {

SpeedReference jerkLimited(const SpeedReference& previous, const SpeedReference& target, const JerkLimits& l,
                           double dt) {
  // The target's own acceleration, plus a first-order approach of the speed error over kApproachTime
  // (a faster, time-optimal approach overshot the acceleration of a ramp by 60 % and excited the
  // rider's sway), limited, then reached at the jerk limit.
  constexpr double kApproachTime = 0.3;  // [s]
  const double error = target.speed - previous.speed;
  const double approach = std::min(error / kApproachTime, error / dt, [](double a, double b) {
    return std::abs(a) < std::abs(b);
  });
  const double wanted = std::clamp(target.acceleration + approach, -l.maxAcceleration, l.maxAcceleration);
  SpeedReference r;
  r.acceleration = previous.acceleration + std::clamp(wanted - previous.acceleration, -l.jerk * dt, l.jerk * dt);
  r.speed = previous.speed + r.acceleration * dt;
  r.position = previous.position + 0.5 * (previous.speed + r.speed) * dt;
  return r;
}

}  // namespace ridersim::control

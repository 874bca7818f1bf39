#include "control/jerk_limited_reference.h"

#include <algorithm>
#include <cmath>

namespace ridersim::control {

SpeedReference jerkLimited(const SpeedReference& previous, const SpeedReference& target, const JerkLimits& l,
                           double dt) {
  const double error = target.speed - previous.speed;
  const double approach = std::min(std::sqrt(2 * l.jerk * std::abs(error)), std::abs(error) / dt);
  const double wanted = std::clamp(target.acceleration + std::copysign(approach, error), -l.maxAcceleration,
                                   l.maxAcceleration);
  SpeedReference r;
  r.acceleration = previous.acceleration + std::clamp(wanted - previous.acceleration, -l.jerk * dt, l.jerk * dt);
  r.speed = previous.speed + r.acceleration * dt;
  r.position = previous.position + 0.5 * (previous.speed + r.speed) * dt;
  return r;
}

}  // namespace ridersim::control

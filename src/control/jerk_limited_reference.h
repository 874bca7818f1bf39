#pragma once
// The product controller's set-point smoothing: the speed reference follows its target (the rider's
// lean, an external profile, a safety mode's braking or speed cap) with bounded acceleration and
// bounded jerk, so that no set-point reaches the wheels as a step in acceleration (a step of the
// braking deceleration asked 0.60·F_z of a wet road and spun the wheels in scenario H).

#include "control/speed_setpoint.h"

namespace ridersim::control {

struct JerkLimits {
  double maxAcceleration = 0;  ///< [m/s²]
  double jerk = 0;             ///< [m/s³]
};

/// The smoothed reference one sample `dt` [s] after `previous`, toward `target`: the target's own
/// acceleration plus the speed error over 0.3 s, limited, then reached at the jerk limit.
SpeedReference jerkLimited(const SpeedReference& previous, const SpeedReference& target, const JerkLimits& limits,
                           double dt);

}  // namespace ridersim::control

#pragma once
// A driver joint's prescribed flexion as a Simbody Motion: q(t) = trajectory(t), with its exact first
// and second time derivatives (motion/joint_trajectory.h is C2), on a one-coordinate (Pin) mobilizer.

#include "core/simbody.h"
#include "motion/joint_trajectory.h"

namespace ridersim::model {

/// Prescribes `mobilizer`'s coordinate to follow `trajectory` (radians from the reference pose).
SimTK::Motion::Custom prescribe(SimTK::MobilizedBody& mobilizer, const motion::JointTrajectory& trajectory);

}  // namespace ridersim::model

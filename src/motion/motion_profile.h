#pragma once
// MotionProfile: the prescribed angle trajectories of the driver's actuated joints (elbow, hip, knee,
// left and right), as read from a motions/ file.
//
// Angles are flexion changes from the driver's reference posture on the vehicle [rad]: 0 is the
// reference posture, positive is more flexion (knee and elbow bend more, the hip folds the trunk
// toward the thigh).

#include <array>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "core/side.h"
#include "motion/joint_trajectory.h"

namespace ridersim::motion {

enum class ActuatedJoint { Elbow = 0, Hip = 1, Knee = 2 };

inline constexpr std::array<ActuatedJoint, 3> kActuatedJoints{ActuatedJoint::Elbow, ActuatedJoint::Hip,
                                                               ActuatedJoint::Knee};

const char* jointName(ActuatedJoint joint);  ///< "elbow", "hip", "knee"

struct MotionProfile {
  std::string name;         ///< file stem, e.g. "panic-crouch"
  std::string description;
  std::string sourceFile;
  /// What reading the file found worth saying but not refusing (an OpenSim table that starts moving).
  std::vector<Diagnostic> warnings;

  const JointTrajectory& trajectory(ActuatedJoint joint, Side side) const {
    return trajectories[static_cast<int>(joint)][sideIndex(side)];
  }
  JointTrajectory& trajectory(ActuatedJoint joint, Side side) {
    return trajectories[static_cast<int>(joint)][sideIndex(side)];
  }
  /// True if every trajectory holds 0 throughout (the driver keeps the reference posture).
  bool isStill() const;
  /// The time after which every trajectory holds its last angle [s].
  double endTime() const;

  std::array<std::array<JointTrajectory, 2>, 3> trajectories;
  /// The driver's lean about its ankles [rad], both sides: dorsiflexion beyond what keeps the COM
  /// over the feet as the knees bend (positive leans the whole body forward). This is how a rider
  /// moves its COM to ride (categories C and D).
  JointTrajectory ankleLean;
};

}  // namespace ridersim::motion

#include "motion/motion_profile.h"

#include <algorithm>

namespace ridersim::motion {

const char* jointName(ActuatedJoint joint) {
  switch (joint) {
    case ActuatedJoint::Elbow: return "elbow";
    case ActuatedJoint::Hip: return "hip";
    case ActuatedJoint::Knee: return "knee";
  }
  return "?";
}

bool MotionProfile::isStill() const {
  for (const auto& joint : trajectories)
    for (const JointTrajectory& t : joint)
      if (!t.isConstant() || t.endAngle() != 0.0) return false;
  return ankleLean.isConstant() && ankleLean.endAngle() == 0.0;
}

double MotionProfile::endTime() const {
  double end = 0;
  for (const auto& joint : trajectories)
    for (const JointTrajectory& t : joint) end = std::max(end, t.endTime());
  return std::max(end, ankleLean.endTime());
}

}  // namespace ridersim::motion

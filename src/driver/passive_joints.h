#pragma once
// Passive torques of the driver's unactuated joints: a Force::Custom applying, at each joint, a
// torque between its proximal and distal segments
//
//     tau = tau0 - K (theta) - C (omega)          (per axis of the joint frame F)
//
// where theta is the rotation vector of the distal frame M relative to the proximal frame F (both
// at the joint centre, coincident in the reference posture), omega the relative angular velocity in
// F, K and C the diagonal stiffness and damping of PassiveJointSpec (muscle tone), and tau0 a
// postural torque held in the State: solved so that the starting posture is a static equilibrium
// for the set support (DriverModel::balanceReferencePosture), then moved slowly by the driver's
// postural adaptation (driver/postural_adaptation.h). The torque acts on the distal segment, its opposite on the
// proximal one. It is a body force: Simbody's mobilizer reactions do not include it.

#include <vector>

#include "core/simbody.h"
#include "driver/joint.h"

namespace ridersim::driver {

struct PassiveJoint {
  JointId joint;
  SimTK::MobilizedBodyIndex proximal, distal;
  SimTK::Transform X_PF;  ///< joint frame in the proximal segment
  SimTK::Transform X_DM;  ///< joint frame in the distal segment
  SimTK::Vec3 stiffness{0}, damping{0};
};

class PassiveJointTorques : public SimTK::Force::Custom::Implementation {
 public:
  PassiveJointTorques(const SimTK::SimbodyMatterSubsystem& matter,
                      const SimTK::GeneralForceSubsystem& forces, std::vector<PassiveJoint> joints);

  const std::vector<PassiveJoint>& joints() const { return joints_; }

  /// The torque joint `k` applies to its distal segment, in Ground [N·m] (Stage::Velocity).
  SimTK::Vec3 torqueOnDistalInGround(const SimTK::State& state, int k) const;
  /// Rotation vector of M relative to F, in F [rad] (Stage::Position).
  SimTK::Vec3 deflection(const SimTK::State& state, int k) const;

  /// Postural torques tau0, one per joint, in each joint's F frame [N·m] (zero by default).
  const std::vector<SimTK::Vec3>& posturalTorques(const SimTK::State& state) const;
  void setPosturalTorques(SimTK::State& state, const std::vector<SimTK::Vec3>& tau0) const;
  /// Orientation of joint k's frame F in Ground (Stage::Position).
  SimTK::Rotation R_GF(const SimTK::State& state, int k) const;

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;
  void realizeTopology(SimTK::State& state) const override;

 private:
  /// Torque in F at joint k, with F's orientation in Ground and the joint's postural torque.
  SimTK::Vec3 torqueInF(const SimTK::State& state, int k, const SimTK::Rotation& R_GF, const SimTK::Vec3& tau0) const;
  /// deflection() with F's orientation in Ground.
  SimTK::Vec3 deflection(const SimTK::State& state, int k, const SimTK::Rotation& R_GF) const;

  const SimTK::SimbodyMatterSubsystem& matter_;
  const SimTK::GeneralForceSubsystem& forces_;
  std::vector<PassiveJoint> joints_;
  mutable SimTK::DiscreteVariableIndex tau0Index_;
};

}  // namespace ridersim::driver

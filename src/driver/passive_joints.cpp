#include "driver/passive_joints.h"

namespace ridersim::driver {

namespace {

using SimTK::Rotation;
using SimTK::State;
using SimTK::Vec3;

using TorqueList = SimTK::Value<std::vector<Vec3>>;

}  // namespace

PassiveJointTorques::PassiveJointTorques(const SimTK::SimbodyMatterSubsystem& matter,
                                         const SimTK::GeneralForceSubsystem& forces,
                                         std::vector<PassiveJoint> joints)
    : matter_(matter), forces_(forces), joints_(std::move(joints)) {}

void PassiveJointTorques::realizeTopology(State& state) const {
  // Changing tau0 invalidates Dynamics: forces are recomputed, positions stay valid.
  tau0Index_ = state.allocateDiscreteVariable(forces_.getMySubsystemIndex(), SimTK::Stage::Dynamics,
                                              new TorqueList(std::vector<Vec3>(joints_.size(), Vec3(0))));
}

const std::vector<Vec3>& PassiveJointTorques::posturalTorques(const State& state) const {
  return TorqueList::downcast(state.getDiscreteVariable(forces_.getMySubsystemIndex(), tau0Index_)).get();
}

void PassiveJointTorques::setPosturalTorques(State& state, const std::vector<Vec3>& tau0) const {
  SimTK_APIARGCHECK_ALWAYS(tau0.size() == joints_.size(), "PassiveJointTorques", "setPosturalTorques",
                           "one torque per passive joint expected");
  TorqueList::updDowncast(state.updDiscreteVariable(forces_.getMySubsystemIndex(), tau0Index_)).upd() = tau0;
}

Rotation PassiveJointTorques::R_GF(const State& state, int k) const {
  const PassiveJoint& j = joints_[k];
  return matter_.getMobilizedBody(j.proximal).getBodyRotation(state) * j.X_PF.R();
}

Vec3 PassiveJointTorques::deflection(const State& state, int k, const Rotation& R_GF) const {
  const PassiveJoint& j = joints_[k];
  const Rotation R_GM = matter_.getMobilizedBody(j.distal).getBodyRotation(state) * j.X_DM.R();
  const SimTK::Vec4 angleAxis = (~R_GF * R_GM).convertRotationToAngleAxis();
  return angleAxis[0] * Vec3(angleAxis[1], angleAxis[2], angleAxis[3]);
}

Vec3 PassiveJointTorques::deflection(const State& state, int k) const { return deflection(state, k, R_GF(state, k)); }

Vec3 PassiveJointTorques::torqueInF(const State& state, int k, const Rotation& R_GF, const Vec3& tau0) const {
  const PassiveJoint& j = joints_[k];
  const Vec3 w_G = matter_.getMobilizedBody(j.distal).getBodyAngularVelocity(state) -
                   matter_.getMobilizedBody(j.proximal).getBodyAngularVelocity(state);
  const Vec3 omega = ~R_GF * w_G;
  return tau0 - j.stiffness.elementwiseMultiply(deflection(state, k, R_GF)) - j.damping.elementwiseMultiply(omega);
}

Vec3 PassiveJointTorques::torqueOnDistalInGround(const State& state, int k) const {
  const Rotation R = R_GF(state, k);
  return R * torqueInF(state, k, R, posturalTorques(state)[k]);
}

void PassiveJointTorques::calcForce(const State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                    SimTK::Vector_<Vec3>&, SimTK::Vector&) const {
  // F's orientation and the postural torques looked up once per joint: each look-up into the state's
  // cache costs as much as the joint's arithmetic.
  const std::vector<Vec3>& tau0 = posturalTorques(state);
  for (int k = 0; k < static_cast<int>(joints_.size()); ++k) {
    const Rotation R = R_GF(state, k);
    const Vec3 tau = R * torqueInF(state, k, R, tau0[k]);
    bodyForces[joints_[k].distal][0] += tau;
    bodyForces[joints_[k].proximal][0] -= tau;
  }
}

SimTK::Real PassiveJointTorques::calcPotentialEnergy(const State& state) const {
  // Exact for the springs as long as each stiffness is isotropic; for the small deflections these
  // joints see, a good measure otherwise.
  SimTK::Real energy = 0;
  const std::vector<Vec3>& tau0 = posturalTorques(state);
  for (int k = 0; k < static_cast<int>(joints_.size()); ++k) {
    const Vec3 theta = deflection(state, k);
    energy += 0.5 * ~theta * joints_[k].stiffness.elementwiseMultiply(theta) - ~tau0[k] * theta;
  }
  return energy;
}

}  // namespace ridersim::driver

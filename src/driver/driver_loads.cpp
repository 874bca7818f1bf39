// DriverModel's loads: joint loads, support forces, actuated torques, and the postural torques that
// make the reference posture a static equilibrium.

#include <algorithm>
#include <cmath>

#include "driver/driver_model.h"

namespace ridersim::driver {

namespace {

using SimTK::SpatialVec;
using SimTK::State;
using SimTK::Vec3;

/// The same force with its moment taken about `to` instead of `from`.
SpatialVec moveMomentPoint(const SpatialVec& load, const Vec3& from, const Vec3& to) {
  return SpatialVec(load[0] + (from - to) % load[1], load[1]);
}

}  // namespace

SpatialVec DriverModel::constraintLoadOnDistal(const State& state, SimTK::ConstraintIndex ix, int distal,
                                               const Vec3& centre) const {
  // Constraint forces are reported at each constrained body's origin with the constraint sign
  // (opposite to applied forces).
  const SimTK::Constraint& c = matter_->getConstraint(ix);
  if (c.isDisabled(state)) return SpatialVec(Vec3(0), Vec3(0));
  const SimTK::Vector_<SpatialVec> forces = c.getConstrainedBodyForcesAsVector(state);
  for (SimTK::ConstrainedBodyIndex k(0); k < c.getNumConstrainedBodies(); ++k) {
    const SimTK::MobilizedBody& b = c.getMobilizedBodyFromConstrainedBody(k);
    if (b.getMobilizedBodyIndex() == bodies_[distal])
      return moveMomentPoint(-forces[k], b.getBodyOriginLocation(state), centre);
  }
  return SpatialVec(Vec3(0), Vec3(0));
}

SpatialVec DriverModel::loadOnDistalAtCentre(const State& state, const JointRealisation& j,
                                             const SimTK::Vector_<SpatialVec>& reactions,
                                             const Vec3& centre) const {
  using Kind = JointRealisation::Kind;
  SpatialVec load;
  switch (j.kind) {
    case Kind::Mobilizer:  // the reaction on the distal body at its M frame, the joint centre
      load = reactions[j.mobilizer];
      break;
    case Kind::ReverseMobilizer:  // the tree runs distal -> proximal: the reaction is on the proximal
      load = -reactions[j.mobilizer];
      break;
    case Kind::Constraint:
      load = constraintLoadOnDistal(state, j.constraint, j.distal, centre);
      if (j.afterRelease.isValid()) load += constraintLoadOnDistal(state, j.afterRelease, j.distal, centre);
      break;
  }
  // The ankles' dorsiflexion lock acts across the joint itself, as a muscle would.
  if (j.lock.isValid()) load += constraintLoadOnDistal(state, j.lock, j.distal, centre);
  return load;
}

std::vector<JointLoad> DriverModel::jointLoads(const State& state) const {
  const SimTK::Vector_<SpatialVec>& reactions = reactions_.of(state);
  std::vector<JointLoad> out;
  for (const JointRealisation& j : joints_) {
    JointLoad l;
    l.joint = j.joint;
    const SimTK::MobilizedBody& distal = matter_->getMobilizedBody(bodies_[j.distal]);
    l.centre = distal.getBodyOriginLocation(state);  // every segment's origin is its proximal joint
    l.inGround = loadOnDistalAtCentre(state, j, reactions, l.centre);
    if (j.passive >= 0) {
      l.passiveTorque = passive_->torqueOnDistalInGround(state, j.passive);
      l.inGround[0] += l.passiveTorque;
    }
    if (j.feedback >= 0) l.inGround[0] += feedback_->torqueOnDistal(state, j.feedback);  // the muscles' too
    const SimTK::Rotation& R_GD = distal.getBodyRotation(state);
    l.inDistal = SpatialVec(~R_GD * l.inGround[0], ~R_GD * l.inGround[1]);
    out.push_back(l);
  }
  return out;
}

std::array<PointLoad, 2> DriverModel::supportLoads(const State& state, SegmentKind kind,
                                                   const std::string& landmark) const {
  const SimTK::Vector_<SpatialVec>& reactions = reactions_.of(state);
  std::array<PointLoad, 2> out;
  for (Side side : kBothSides) {
    // The weld's reaction is the support's force on the segment at the segment origin; the driver
    // pushes back with the opposite.
    const int segment = segments_.indexOf(kind, side);
    const SimTK::MobilizedBody& b = matter_->getMobilizedBody(bodies_[segment]);
    PointLoad& p = out[sideIndex(side)];
    p.point = b.findStationLocationInGround(state, segments_.segments[segment].landmark(landmark));
    p.load = moveMomentPoint(-reactions[bodies_[segment]], b.getBodyOriginLocation(state), p.point);
  }
  return out;
}

std::array<PointLoad, 2> DriverModel::footForces(const State& state) const {
  return supportLoads(state, SegmentKind::Foot, "sole_centre");
}

std::array<PointLoad, 2> DriverModel::handForces(const State& state) const {
  std::array<PointLoad, 2> out;
  for (int side = 0; side < 2; ++side) {
    // The coupling pushes on the hand; the hand pushes on the bar with the opposite.
    const interface::GripLoad onHand = grip_->loadOnHand(state, side);
    out[side].point = onHand.point;
    out[side].load = SpatialVec(-onHand.moment, -onHand.force);
  }
  return out;
}

double DriverModel::fastestJointDampingRate() const {
  double fastest = 0;
  for (const JointRealisation& j : joints_) {
    // A welded foot does not turn on its ankle; a foot that can step off does.
    if (j.passive < 0 || (j.joint.kind == JointKind::Ankle && !attachment_.releasableFeet)) continue;
    const anthropometry::Segment& seg = segments_.segments[j.distal];
    const Vec3 damping = passive_->joints()[j.passive].damping +
                         Vec3(j.joint.kind == JointKind::Wrist ? grip_->spec().torsionalDamping : 0.0);
    for (int axis = 0; axis < 3; ++axis) {
      // About the joint centre (the segment's origin), along a segment axis.
      const double inertia = seg.inertia[axis] + seg.mass * (seg.com.normSqr() - seg.com[axis] * seg.com[axis]);
      fastest = std::max(fastest, damping[axis] / inertia);
    }
  }
  return fastest;
}

double DriverModel::prepareStanding(State& state, const Vec3& handsOnBar) const {
  grip_->setStandingLoad(state, 0.5 * handsOnBar);
  return balanceReferencePosture(state);
}

double DriverModel::actuatedTorque(const State& state, JointKind kind, Side side) const {
  SimTK::Vector motionForces;
  matter_->findMotionForces(state, motionForces);
  // findMotionForces has the sign of a constraint force; the motor supplies the opposite.
  return -matter_->getMobilizedBody(actuated(kind, side).mobilizer).getOneFromUPartition(state, 0, motionForces);
}

double DriverModel::balanceReferencePosture(State& state) const {
  const auto& system = SimTK::MultibodySystem::downcast(matter_->getSystem());
  // Rows: the driver's unactuated mobilities (the balls, and the frontal-plane hips' ab/adduction);
  // columns: 3 torque components per passive joint, in its F frame.
  std::vector<int> rows;
  for (const JointRealisation& j : joints_) {
    if (j.abduction.isValid()) rows.push_back(matter_->getMobilizedBody(j.abduction).getFirstUIndex(state));
    if (j.kind == JointRealisation::Kind::Constraint || isActuated(j.joint.kind)) continue;
    const SimTK::MobilizedBody& b = matter_->getMobilizedBody(j.mobilizer);
    for (int k = 0; k < b.getNumU(state); ++k) rows.push_back(b.getFirstUIndex(state) + k);
  }
  const int nr = static_cast<int>(rows.size());
  const int nj = static_cast<int>(passive_->joints().size());

  // Applied generalized forces at rest, without postural torques.
  State rest = state;
  rest.updU() = 0;
  passive_->setPosturalTorques(rest, std::vector<Vec3>(nj, Vec3(0)));
  system.realize(rest, SimTK::Stage::Dynamics);
  SimTK::Vector applied;
  matter_->multiplyBySystemJacobianTranspose(rest, system.getRigidBodyForces(rest, SimTK::Stage::Dynamics),
                                             applied);
  applied += system.getMobilityForces(rest, SimTK::Stage::Dynamics);

  SimTK::Matrix torqueMap(nr, 3 * nj);  // generalized force per unit postural torque
  SimTK::Vector_<SpatialVec> unit(matter_->getNumBodies());
  SimTK::Vector column;
  for (int k = 0; k < nj; ++k) {
    const PassiveJoint& pj = passive_->joints()[k];
    const SimTK::Rotation R_GF = matter_->getMobilizedBody(pj.proximal).getBodyRotation(rest) * pj.X_PF.R();
    for (int axis = 0; axis < 3; ++axis) {
      Vec3 e(0);
      e[axis] = 1;
      unit.setToZero();
      unit[pj.distal][0] = R_GF * e;
      unit[pj.proximal][0] = -(R_GF * e);
      matter_->multiplyBySystemJacobianTranspose(rest, unit, column);
      for (int r = 0; r < nr; ++r) torqueMap(r, 3 * k + axis) = column[rows[r]];
    }
  }
  SimTK::Matrix G;
  matter_->calcG(rest, G);  // constraint equations x mobilities
  SimTK::Matrix Gt(nr, std::max(1, G.nrow()));
  Gt = 0;
  for (int r = 0; r < nr; ++r)
    for (int c = 0; c < G.nrow(); ++c) Gt(r, c) = G(c, rows[r]);
  SimTK::Vector f(nr);
  for (int r = 0; r < nr; ++r) f[r] = applied[rows[r]];

  // Equilibrium on these rows: f + T tau0 - G^T lambda = 0. Remove what the loop reactions can
  // carry (project onto the complement of range(G^T)), then take the minimum-norm tau0.
  const SimTK::FactorQTZ loops(Gt);
  auto project = [&](const SimTK::Vector& v) {
    SimTK::Vector lambda;
    loops.solve(v, lambda);
    return SimTK::Vector(v - Gt * lambda);
  };
  SimTK::Matrix projected(nr, 3 * nj);
  for (int c = 0; c < 3 * nj; ++c) projected(c) = project(torqueMap(c));
  SimTK::Vector tau0;
  SimTK::FactorQTZ(projected).solve(SimTK::Vector(-project(f)), tau0);

  std::vector<Vec3> torques(nj);
  for (int k = 0; k < nj; ++k) torques[k] = Vec3(tau0[3 * k], tau0[3 * k + 1], tau0[3 * k + 2]);
  passive_->setPosturalTorques(state, torques);
  const SimTK::Vector residual = project(SimTK::Vector(f + torqueMap * tau0));
  return residual.normInf();
}

}  // namespace ridersim::driver

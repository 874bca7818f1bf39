#include "interface/grip_coupling.h"

namespace ridersim::interface {

namespace {

using SimTK::Rotation;
using SimTK::State;
using SimTK::Vec3;

Vec3 rotationVector(const Rotation& R) {
  const SimTK::Vec4 aa = R.convertRotationToAngleAxis();
  return aa[0] * Vec3(aa[1], aa[2], aa[3]);
}

}  // namespace

GripCoupling::GripCoupling(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::GeneralForceSubsystem& forces,
                           GripSpec spec, std::array<GripPoint, 2> grips)
    : matter_(matter), spec_(spec), grips_(grips), memory_(forces), deflections_(forces, SimTK::Stage::Velocity) {}

void GripCoupling::realizeTopology(State& state) const {
  memory_.allocate(state);
  deflections_.allocate(state);
}

const GripCoupling::Deflection& GripCoupling::deflection(const State& state, int side) const {
  return deflections_.get(state, [&](std::array<Deflection, 2>& both) {
    for (int k = 0; k < 2; ++k) both[k] = computeDeflection(state, k);
  })[side];
}

GripCoupling::Deflection GripCoupling::computeDeflection(const State& state, int side) const {
  const GripPoint& g = grips_[side];
  const SimTK::MobilizedBody& hand = matter_.getMobilizedBody(g.hand);
  const SimTK::MobilizedBody& bar = matter_.getMobilizedBody(g.handlebar);
  Deflection out;
  out.R_GB = bar.getBodyRotation(state);
  const Vec3 p = hand.findStationLocationInGround(state, g.handStation);
  const Vec3 q = bar.findStationLocationInGround(state, g.barStation);
  const Vec3 vp = hand.findStationVelocityInGround(state, g.handStation);
  // Velocity of the bar's material point that coincides with the hand point: the rate of d in the
  // bar's axes is the velocity relative to the bar.
  const Vec3 vq = bar.findStationVelocityInGround(state, bar.findStationAtGroundPoint(state, p));
  out.d = ~out.R_GB * (p - q);
  out.dDot = ~out.R_GB * (vp - vq);
  const Rotation R_BH = ~out.R_GB * hand.getBodyRotation(state);
  out.theta = rotationVector(R_BH * ~g.R_BH0);
  out.omega = ~out.R_GB * (hand.getBodyAngularVelocity(state) - bar.getBodyAngularVelocity(state));
  out.handPoint = p;
  return out;
}

GripLoad GripCoupling::loadOnHand(const State& state, int side) const {
  GripLoad load;
  const Deflection& def = deflection(state, side);
  load.point = def.handPoint;
  if (memory_.get(state).released[side]) return load;
  const Vec3 f = spec_.stiffness.elementwiseMultiply(memory_.get(state).restOffset[side] - def.d) -
                 spec_.damping.elementwiseMultiply(def.dDot);
  const Vec3 m = -spec_.torsionalStiffness * def.theta - spec_.torsionalDamping * def.omega;
  load.force = def.R_GB * f;
  load.moment = def.R_GB * m;
  return load;
}

void GripCoupling::setStandingLoad(State& state, const Vec3& handOnBar) const {
  // At rest with d = 0 the hand feels K d0; it pushes the bar with the opposite.
  Memory& mem = memory_.upd(state);
  for (int side = 0; side < 2; ++side) {
    for (int k = 0; k < 3; ++k) mem.restOffset[side][k] = -handOnBar[k] / spec_.stiffness[k];
  }
}

void GripCoupling::shiftLoad(State& state, int side, const Vec3& change) const {
  const Vec3 inBar = ~matter_.getMobilizedBody(grips_[side].handlebar).getBodyRotation(state) * change;
  Vec3& d0 = memory_.upd(state).restOffset[side];
  for (int k = 0; k < 3; ++k) d0[k] += inBar[k] / spec_.stiffness[k];
}

bool GripCoupling::released(const State& state, int side) const { return memory_.get(state).released[side]; }

void GripCoupling::release(State& state, int side) const { memory_.upd(state).released[side] = true; }

void GripCoupling::calcForce(const State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                             SimTK::Vector_<Vec3>&, SimTK::Vector&) const {
  for (int side = 0; side < 2; ++side) {
    if (memory_.get(state).released[side]) continue;
    const GripPoint& g = grips_[side];
    const GripLoad load = loadOnHand(state, side);
    const SimTK::MobilizedBody& hand = matter_.getMobilizedBody(g.hand);
    const SimTK::MobilizedBody& bar = matter_.getMobilizedBody(g.handlebar);
    hand.applyForceToBodyPoint(state, g.handStation, load.force, bodyForces);
    hand.applyBodyTorque(state, load.moment, bodyForces);
    // Equal and opposite on the bar, at the same point of space.
    bar.applyForceToBodyPoint(state, bar.findStationAtGroundPoint(state, load.point), -load.force, bodyForces);
    bar.applyBodyTorque(state, -load.moment, bodyForces);
  }
}

SimTK::Real GripCoupling::calcPotentialEnergy(const State& state) const {
  SimTK::Real e = 0;
  for (int side = 0; side < 2; ++side) {
    if (memory_.get(state).released[side]) continue;
    const Deflection& def = deflection(state, side);
    const Vec3 stretch = def.d - memory_.get(state).restOffset[side];
    e += 0.5 * ~stretch * spec_.stiffness.elementwiseMultiply(stretch) +
         0.5 * spec_.torsionalStiffness * def.theta.normSqr();
  }
  return e;
}

}  // namespace ridersim::interface

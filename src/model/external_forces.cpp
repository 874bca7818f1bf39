#include "model/external_forces.h"

#include "vehicle/chassis_heading.h"

namespace ridersim::model {

ExternalForces::ExternalForces(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::GeneralForceSubsystem& forces,
                               SimTK::MobilizedBodyIndex chassis, std::vector<AppliedForce> applied)
    : matter_(matter), chassis_(chassis), applied_(std::move(applied)), directions_(forces) {}

void ExternalForces::realizeTopology(SimTK::State& state) const { directions_.allocate(state); }

SimTK::Vec3 directionInGround(ForceDirection direction, const SimTK::Vec3& forward, const SimTK::Vec3& groundDirection) {
  const SimTK::Vec3 left = SimTK::cross(SimTK::Vec3(0, 1, 0), forward);
  switch (direction) {
    case ForceDirection::Forward: return forward;
    case ForceDirection::Backward: return -forward;
    case ForceDirection::Left: return left;
    case ForceDirection::Right: return -left;
    case ForceDirection::Ground: return groundDirection;
  }
  return groundDirection;
}

void ExternalForces::resolveDirection(SimTK::State& state, int k) const {
  const SimTK::Vec3 forward = vehicle::chassisHeadingOnGround(matter_.getMobilizedBody(chassis_).getBodyRotation(state));
  const AppliedForce& a = applied_[k];
  std::vector<SimTK::Vec3>& d = directions_.upd(state);
  d.resize(applied_.size(), SimTK::Vec3(0));
  d[k] = directionInGround(a.direction, forward, a.groundDirection);
}

SimTK::Vec3 ExternalForces::force(const SimTK::State& state, int k) const {
  const std::vector<SimTK::Vec3>& d = directions_.get(state);
  if (k >= static_cast<int>(d.size())) return SimTK::Vec3(0);
  return applied_[k].pulse.value(state.getTime()) * d[k];
}

SimTK::Vec3 ExternalForces::total(const SimTK::State& state) const {
  SimTK::Vec3 sum(0);
  for (int k = 0; k < static_cast<int>(applied_.size()); ++k) sum += force(state, k);
  return sum;
}

void ExternalForces::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                               SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  for (int k = 0; k < static_cast<int>(applied_.size()); ++k) {
    const SimTK::Vec3 f = force(state, k);
    if (f.normSqr() == 0) continue;
    matter_.getMobilizedBody(applied_[k].body).applyForceToBodyPoint(state, applied_[k].station, f, bodyForces);
  }
}

}  // namespace ridersim::model

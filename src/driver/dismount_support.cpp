#include "driver/dismount_support.h"

#include <algorithm>

namespace ridersim::driver {

namespace {

using SimTK::SpatialVec;
using SimTK::State;
using SimTK::Transform;
using SimTK::Vec3;

}  // namespace

DismountSupport::DismountSupport(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::GeneralForceSubsystem& forces,
                                 SimTK::MobilizedBodyIndex pelvis, SimTK::MobilizedBodyIndex platform, Transform X_PS,
                                 std::function<Vec3(const State&)> com, double weight, StepOffSpec spec)
    : matter_(matter),
      pelvis_(pelvis),
      platform_(platform),
      X_PS_(X_PS),
      com_(std::move(com)),
      weight_(weight),
      spec_(spec),
      memory_(forces) {}

void DismountSupport::realizeTopology(State& state) const { memory_.allocate(state); }

double DismountSupport::fastestDampingRate() const {
  const SimTK::MassProperties mp = matter_.getMobilizedBody(pelvis_).getBody().getDefaultRigidBodyMassProperties();
  const SimTK::Vec3 inertia = mp.getUnitInertia().getMoments() * mp.getMass();  // about the origin
  return std::max(spec_.damping / mp.getMass(), spec_.torsionalDamping / std::min({inertia[0], inertia[1], inertia[2]}));
}

DismountSupport::Phase DismountSupport::phase(const State& state) const { return memory_.get(state).phase; }

void DismountSupport::holdOnPlatform(State& state) const {
  const Transform X_GP = matter_.getMobilizedBody(platform_).getBodyTransform(state);
  const Transform X_GB = matter_.getMobilizedBody(pelvis_).getBodyTransform(state);
  Memory& m = memory_.upd(state);
  m.phase = Phase::OnPlatform;
  m.X_anchor = ~X_GP * X_GB;
}

void DismountSupport::stepDown(State& state) const {
  const Transform X_GS = matter_.getMobilizedBody(platform_).getBodyTransform(state) * X_PS_;
  const Transform X_GB = matter_.getMobilizedBody(pelvis_).getBodyTransform(state);
  // Back: the stance frame's -x, horizontal; down: the standing surface's height above the ground.
  Vec3 back = -X_GS.R().x();
  back[1] = 0;
  back = back.normalize();
  Memory& m = memory_.upd(state);
  m.phase = Phase::OnGround;
  m.X_anchor = X_GB;
  m.start = state.getTime();
  m.path = spec_.stepBack * back + Vec3(0, -std::max(0.0, X_GS.p()[1]), 0);
}

DismountSupport::Anchor DismountSupport::anchor(const State& state) const {
  const Memory& m = memory_.get(state);
  Anchor a;
  if (m.phase == Phase::OnPlatform) {
    const SimTK::MobilizedBody& platform = matter_.getMobilizedBody(platform_);
    a.X_GA = platform.getBodyTransform(state) * m.X_anchor;
    a.velocity = platform.findStationVelocityInGround(state, m.X_anchor.p());
    a.angularVelocity = platform.getBodyAngularVelocity(state);
    return a;
  }
  // Smooth step s = 3x² - 2x³ over the step's duration.
  const double x = std::clamp((state.getTime() - m.start) / spec_.stepDuration, 0.0, 1.0);
  const double s = x * x * (3 - 2 * x), sDot = 6 * x * (1 - x) / spec_.stepDuration;
  a.X_GA = Transform(m.X_anchor.R(), m.X_anchor.p() + s * m.path);
  a.velocity = sDot * m.path;
  return a;
}

SpatialVec DismountSupport::springLoad(const State& state, const Anchor& a) const {
  const SimTK::MobilizedBody& pelvis = matter_.getMobilizedBody(pelvis_);
  const Transform& X_GB = pelvis.getBodyTransform(state);
  // The rotation from the pelvis's orientation to the anchor's, as a rotation vector in Ground.
  const SimTK::Vec4 aa = (a.X_GA.R() * ~X_GB.R()).convertRotationToAngleAxis();
  const Vec3 angle = aa[0] * Vec3(aa[1], aa[2], aa[3]);
  const Vec3 force = spec_.stiffness * (a.X_GA.p() - X_GB.p()) + spec_.damping * (a.velocity - pelvis.getBodyOriginVelocity(state));
  const Vec3 moment = spec_.torsionalStiffness * angle +
                      spec_.torsionalDamping * (a.angularVelocity - pelvis.getBodyAngularVelocity(state));
  return SpatialVec(moment, force);
}

void DismountSupport::calcForce(const State& state, SimTK::Vector_<SpatialVec>& bodyForces, SimTK::Vector_<Vec3>&,
                                SimTK::Vector&) const {
  const Phase phase = memory_.get(state).phase;
  if (phase == Phase::Off) return;
  const SimTK::MobilizedBody& pelvis = matter_.getMobilizedBody(pelvis_);
  const SpatialVec load = springLoad(state, anchor(state));
  pelvis.applyBodyForce(state, load, bodyForces);
  if (phase == Phase::OnPlatform) {
    // Equal and opposite on the platform, at the pelvis origin's point of space.
    const SimTK::MobilizedBody& platform = matter_.getMobilizedBody(platform_);
    const Vec3 at = platform.findStationAtGroundPoint(state, pelvis.getBodyOriginLocation(state));
    platform.applyForceToBodyPoint(state, at, -load[1], bodyForces);
    platform.applyBodyTorque(state, -load[0], bodyForces);
    return;
  }
  // The rider's weight, carried by the ground at the rider's COM.
  const Vec3 com = com_(state);
  pelvis.applyForceToBodyPoint(state, pelvis.findStationAtGroundPoint(state, com), Vec3(0, weight_, 0), bodyForces);
}

SimTK::Real DismountSupport::calcPotentialEnergy(const State& state) const {
  if (memory_.get(state).phase == Phase::Off) return 0;
  const Anchor a = anchor(state);
  const Transform& X_GB = matter_.getMobilizedBody(pelvis_).getBodyTransform(state);
  const double angle = (a.X_GA.R() * ~X_GB.R()).convertRotationToAngleAxis()[0];
  return 0.5 * spec_.stiffness * (a.X_GA.p() - X_GB.p()).normSqr() + 0.5 * spec_.torsionalStiffness * angle * angle;
}

}  // namespace ridersim::driver

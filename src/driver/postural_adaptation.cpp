#include "driver/postural_adaptation.h"

namespace ridersim::driver {

namespace {

using SimTK::State;
using SimTK::Vec3;

}  // namespace

PosturalAdaptation::PosturalAdaptation(const DriverModel& model, const Vec3& handsOnBar, double period,
                                       GripReleaseCallback onRelease)
    : SimTK::PeriodicEventHandler(period),
      model_(model),
      handsOnBar_(handsOnBar),
      period_(period),
      onRelease_(std::move(onRelease)) {}

void PosturalAdaptation::restoreHandLoads(State& state) const {
  const interface::GripCoupling& grips = model_.grips();
  const double rate = period_ / model_.posturalControl().handLoadTimeConstant;
  const SimTK::SimbodyMatterSubsystem& matter = model_.matter();
  for (int side = 0; side < 2; ++side) {
    if (grips.released(state, side)) continue;
    const Vec3 onHand = grips.loadOnHand(state, side).force;
    const SimTK::Rotation& R_GB = matter.getMobilizedBody(grips.grip(side).handlebar).getBodyRotation(state);
    // The bar is to push this hand with the opposite of what the hand is to exert on it [Ground].
    const Vec3 wanted = -(R_GB * (0.5 * handsOnBar_));
    grips.shiftLoad(state, side, rate * (wanted - onHand));
  }
}

void PosturalAdaptation::handleEvent(State& state, SimTK::Real, bool&) const {
  const auto& system = SimTK::MultibodySystem::downcast(model_.matter().getSystem());
  system.realize(state, SimTK::Stage::Velocity);
  const interface::GripCoupling& grips = model_.grips();
  for (int side = 0; side < 2; ++side) {
    if (grips.released(state, side)) continue;
    const double load = grips.loadOnHand(state, side).force.norm();
    if (load > grips.spec().maxForce) {
      grips.release(state, side);
      if (onRelease_) onRelease_(state.getTime(), side, load);
    }
  }
  restoreHandLoads(state);
}

}  // namespace ridersim::driver

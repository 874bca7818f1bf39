#include "driver/step_off.h"

#include <cmath>

namespace ridersim::driver {

StepOff::StepOff(const DriverModel& model, const DismountSupport& support, StepOffSpec spec,
                 std::function<void(double, const std::string&)> onLeave)
    : model_(model), support_(support), spec_(spec), onLeave_(std::move(onLeave)) {}

SimTK::Real StepOff::getNextEventTime(const SimTK::State& state, bool includeCurrentTime) const {
  const double t = state.getTime();
  for (double next : {spec_.time, spec_.time + spec_.secondFootDelay})
    if (next > t || (includeCurrentTime && next == t)) return next;
  return SimTK::Infinity;
}

void StepOff::handleEvent(SimTK::State& state, SimTK::Real, bool&) const {
  const auto& system = SimTK::MultibodySystem::downcast(model_.matter().getSystem());
  system.realize(state, SimTK::Stage::Velocity);
  const double t = state.getTime();
  const bool first = !model_.footReleased(state, Side::Left);
  const bool second = std::abs(t - (spec_.time + spec_.secondFootDelay)) < 1e-9;
  // The support's anchor is taken from the pose before anything is unlocked.
  if (second)
    support_.stepDown(state);
  else if (first)
    support_.holdOnPlatform(state);
  if (first) {
    model_.releaseFoot(state, Side::Left);
    for (int side = 0; side < 2; ++side) model_.grips().release(state, side);
    if (onLeave_) onLeave_(t, "the left foot and both hands leave the vehicle");
  }
  if (second && !model_.footReleased(state, Side::Right)) {
    model_.releaseFoot(state, Side::Right);
    if (onLeave_) onLeave_(t, "the right foot leaves the platform");
  }
}

}  // namespace ridersim::driver

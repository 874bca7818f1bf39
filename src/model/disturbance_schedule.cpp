#include "model/disturbance_schedule.h"

#include <cmath>

namespace ridersim::model {

namespace {
/// Two event times closer than this are the same instant (Simbody hands the handler its own time back).
constexpr double kSameInstant = 1e-9;
}  // namespace

DisturbanceSchedule::DisturbanceSchedule(const SimTK::MultibodySystem& system, const ExternalForces& forces,
                                         std::function<void(double, int, bool)> onEvent)
    : system_(system), forces_(forces), onEvent_(std::move(onEvent)) {}

SimTK::Real DisturbanceSchedule::getNextEventTime(const SimTK::State& state, bool includeCurrentTime) const {
  const double t = state.getTime();
  double next = SimTK::Infinity;
  for (const AppliedForce& a : forces_.applied())
    for (double at : {a.pulse.start, a.pulse.end()})
      if (at > t || (includeCurrentTime && at == t)) next = std::min(next, at);
  return next;
}

void DisturbanceSchedule::handleEvent(SimTK::State& state, SimTK::Real, bool&) const {
  system_.realize(state, SimTK::Stage::Position);
  const double t = state.getTime();
  const std::vector<AppliedForce>& applied = forces_.applied();
  for (int k = 0; k < static_cast<int>(applied.size()); ++k) {
    if (std::abs(applied[k].pulse.start - t) < kSameInstant) {
      forces_.resolveDirection(state, k);
      if (onEvent_) onEvent_(t, k, true);
    }
    if (std::abs(applied[k].pulse.end() - t) < kSameInstant && onEvent_) onEvent_(t, k, false);
  }
}

}  // namespace ridersim::model

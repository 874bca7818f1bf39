#include "sim/interface_monitor.h"

#include <fmt/format.h>

namespace ridersim::sim {

namespace {

using interface::FootContactState;

std::string describe(FootContactState state, const interface::LoadCellReading& r, const interface::SoleOutline& sole) {
  switch (state) {
    case FootContactState::Lifting:
      return fmt::format("the weld pulls the foot down with {:.1f} N", -r.normal);
    case FootContactState::Tipping:
      return fmt::format("centre of pressure at x = {:.3f} m, z = {:.3f} m, outside the sole "
                         "(heel {:.3f}, toe {:.3f}, half width {:.3f} m)",
                         r.cop[0], r.cop[2], sole.heelX, sole.toeX, sole.halfWidth);
    case FootContactState::Sliding:
      return fmt::format("shear {:.1f} N on a normal force of {:.1f} N", r.shear.norm(), r.normal);
    case FootContactState::Standing:
      return fmt::format("normal force {:.1f} N", r.normal);
  }
  return "";
}

RunEventKind eventKind(FootContactState state) {
  switch (state) {
    case FootContactState::Lifting:
    case FootContactState::Tipping: return RunEventKind::FootLiftOff;
    case FootContactState::Sliding: return RunEventKind::FootSlip;
    case FootContactState::Standing: return RunEventKind::FootContactRestored;
  }
  return RunEventKind::FootContactRestored;
}

}  // namespace

InterfaceMonitor::InterfaceMonitor(const SimTK::MultibodySystem& system, const model::AttachedDriver& driver, double period,
                                   std::shared_ptr<control::EventLog> log)
    : SimTK::PeriodicEventHandler(period),
      system_(system),
      driver_(driver),
      support_(driver.footSupport()),
      log_(std::move(log)) {}

void InterfaceMonitor::handleEvent(SimTK::State& state, SimTK::Real, bool&) const {
  system_.realize(state, SimTK::Stage::Acceleration);
  const model::ContactForces contact = driver_.contactForces(state);
  for (Side side : kBothSides) {
    const int k = sideIndex(side);
    if (!driver_.footOnPlatform(state, side)) continue;  // stepped off: nothing to watch
    const interface::SoleOutline& sole = support_.soles[k];
    const FootContactState now = interface::classifyFoot(contact.cells[k], sole, support_.frictionCoefficient);
    if (now == last_[k]) continue;
    log_->add(state.getTime(), eventKind(now), contact.cells[k].normal,
              fmt::format("{} foot: {}", sideName(side), describe(now, contact.cells[k], sole)));
    last_[k] = now;
  }
}

}  // namespace ridersim::sim

#include "sim/interface_monitor.h"

#include <fmt/format.h>

namespace ridersim::sim {

namespace {

using interface::FootContact;

std::string describeOffSole(const FootContact& f, const interface::LoadCellReading& r, const interface::SoleOutline& sole) {
  if (f.lifting) return fmt::format("the weld pulls the foot down with {:.1f} N", -r.normal);
  return fmt::format("centre of pressure at x = {:.3f} m, z = {:.3f} m, outside the sole "
                     "(heel {:.3f}, toe {:.3f}, half width {:.3f} m)",
                     r.cop[0], r.cop[2], sole.heelX, sole.toeX, sole.halfWidth);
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
    const FootContact now = interface::classifyFoot(contact.cells[k], sole, support_.frictionCoefficient);
    const FootContact before = last_[k];
    if (now == before) continue;
    const interface::LoadCellReading& r = contact.cells[k];
    const std::string foot = fmt::format("{} foot: ", sideName(side));
    // Each condition's onset is its own event, so a foot that tips and then slides logs both.
    // A foot that tips and then would pull logs both: the pull is when the weld starts to hold it down.
    if ((now.lifting && !before.lifting) || (now.tipping && !before.offSole()))
      log_->add(state.getTime(), RunEventKind::FootLiftOff, r.normal, foot + describeOffSole(now, r, sole));
    if (now.sliding && !before.sliding)
      log_->add(state.getTime(), RunEventKind::FootSlip, r.normal,
                foot + fmt::format("shear {:.1f} N on a normal force of {:.1f} N", r.shear.norm(), r.normal));
    if (now.standing())
      log_->add(state.getTime(), RunEventKind::FootContactRestored, r.normal,
                foot + fmt::format("normal force {:.1f} N", r.normal));
    last_[k] = now;
  }
}

}  // namespace ridersim::sim

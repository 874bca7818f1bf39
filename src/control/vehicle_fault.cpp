#include "control/vehicle_fault.h"

#include <fmt/format.h>

namespace ridersim::control {

VehicleFault::VehicleFault(const ControllerMemory& memory, VehicleFaultSettings settings, double period,
                           std::shared_ptr<EventLog> log)
    : SafetyMode(memory, period, std::move(log)), settings_(settings) {}

void VehicleFault::handleEvent(SimTK::State& state, SimTK::Real, bool&) const {
  // (A sample time is count·period: the fault's sample may sit a rounding error before its time.)
  if (raised_ || state.getTime() < settings_.time - 1e-9) return;
  raised_ = true;
  const bool timed = settings_.action == SafetyAction::ControlledShutdown;
  act(state, settings_.action, state.getTime(), RunEventKind::VehicleFault, timed ? settings_.brakingTime() : 0.0,
      timed ? fmt::format("a vehicle fault: to rest within {:.2f} s (braking planned over {:.2f} s), then the motors off",
                          settings_.stopWithin, settings_.brakingTime())
            : std::string("a vehicle fault"));
}

}  // namespace ridersim::control

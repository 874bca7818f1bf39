#include "control/torque_headroom.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace ridersim::control {

TorqueHeadroom::TorqueHeadroom(const ControllerMemory& memory, TorqueHeadroomSettings settings, double period,
                               std::shared_ptr<EventLog> log)
    : SafetyMode(memory, period, std::move(log)), settings_(settings) {}

void TorqueHeadroom::handleEvent(SimTK::State& state, SimTK::Real, bool&) const {
  if (memory().safetyActive(state) || reduced_) return;
  const double t = state.getTime();
  const double share = std::abs(memory().totalTorque(state)) / settings_.peakWheelTorque;
  const auto above = [&](double limit, std::optional<double>& since) {
    if (share < limit) since.reset();
    else if (!since) since = t;
    return since && t - *since >= settings_.holdTime - 1e-9;
  };
  if (above(settings_.warningShare, warningSince_) && !warned_) {
    warned_ = true;
    log().add(t, RunEventKind::TorqueHeadroomWarning, share,
              fmt::format("the command has been at {:.0f} % or more of the motors' peak for {:.0f} ms (now {:.0f} %)",
                          settings_.warningShare * 100, settings_.holdTime * 1e3, share * 100));
  }
  if (above(settings_.reductionShare, reductionSince_)) {
    reduced_ = true;
    const double cap = std::max(0.0, std::abs(memory().speedReference(state)) - settings_.speedReduction);
    act(state, SafetyAction::SpeedCap, t, RunEventKind::TorqueHeadroomSpeedReduction, cap,
              fmt::format("the command has been at {:.0f} % or more of the motors' peak for {:.0f} ms: speed capped "
                          "at {:.2f} m/s",
                          settings_.reductionShare * 100, settings_.holdTime * 1e3, cap));
  }
}

}  // namespace ridersim::control

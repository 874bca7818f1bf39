#include "control/pitch_limit_shutdown.h"

#include <algorithm>

#include <fmt/format.h>

namespace ridersim::control {

PitchLimitShutdown::PitchLimitShutdown(const ControllerMemory& memory, const vehicle::VehicleSensors& sensors,
                                       PitchLimitSettings settings, double period, std::shared_ptr<EventLog> log)
    : SafetyMode(memory, period, std::move(log)), sensors_(sensors), settings_(settings) {}

void PitchLimitShutdown::handleEvent(SimTK::State& state, SimTK::Real, bool&) const {
  if (memory().mode(state) == ControllerMode::Shutdown) return;  // once
  const double t = state.getTime();
  const double pitch = sensors_.imu(state).pitch;
  // How far past the nearer limit, positive beyond it.
  const SampledExcess now{t, std::max(-pitch - settings_.backward, pitch - settings_.forward)};
  const SampledExcess before = last_.value_or(now);
  last_ = now;
  if (now.value < 0) return;
  const double deg = 180 / SimTK::Pi;
  act(state, SafetyAction::Shutdown, crossingTime(before, now), RunEventKind::PitchLimitShutdown, pitch * deg,
      fmt::format("chassis pitch {:.2f}° passed the {} limit of {:.1f}°: motors off from the sample at {:.3f} s",
                  pitch * deg, pitch < 0 ? "backward" : "forward",
                  (pitch < 0 ? settings_.backward : settings_.forward) * deg, t));
}

}  // namespace ridersim::control

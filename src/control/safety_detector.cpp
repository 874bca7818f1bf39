#include "control/safety_detector.h"

#include <cmath>

#include <fmt/format.h>

namespace ridersim {

namespace {

/// Fires only on a falling transition (the witness going from safe, > 0, to tripped, < 0).
void fireOnFallingSignOnly(SimTK::TriggeredEventHandler& h) {
  h.getTriggerInfo().setTriggerOnRisingSignTransition(false);
  h.getTriggerInfo().setTriggerOnFallingSignTransition(true);
}

/// Puts the controller into the safety state once, logging why.
void trip(const ControllerMemory& memory, SimTK::State& state, EventLog& log, RunEvent event) {
  if (memory.mode(state) != ControllerMode::Riding) return;
  memory.startBraking(state);
  log.add(std::move(event));
}

}  // namespace

PlatformForceWitness::PlatformForceWitness(const ControllerMemory& memory, PlatformForceFunction force,
                                           SafetySettings settings, std::shared_ptr<EventLog> log)
    : SimTK::TriggeredEventHandler(SimTK::Stage::Acceleration),
      memory_(memory),
      force_(std::move(force)),
      settings_(settings),
      log_(std::move(log)) {
  fireOnFallingSignOnly(*this);
}

SimTK::Real PlatformForceWitness::getValue(const SimTK::State& state) const {
  if (memory_.mode(state) != ControllerMode::Riding) return 1.0;  // disarmed after the trip
  return settings_.forceRiseThreshold - (force_(state) - settings_.staticPlatformForce);
}

void PlatformForceWitness::handleEvent(SimTK::State& state, SimTK::Real, bool&) const {
  const double rise = force_(state) - settings_.staticPlatformForce;
  trip(memory_, state, *log_,
       {state.getTime(), "safety_trigger_platform_force", rise,
        fmt::format("platform force rose {:.1f} N above standing ({:.1f} N): threshold {:.0f} N; braking",
                    rise, settings_.staticPlatformForce, settings_.forceRiseThreshold)});
}

PitchWitness::PitchWitness(const ControllerMemory& memory, const VehicleSensors& sensors,
                           SafetySettings settings, std::shared_ptr<EventLog> log)
    : SimTK::TriggeredEventHandler(SimTK::Stage::Velocity),
      memory_(memory),
      sensors_(sensors),
      settings_(settings),
      log_(std::move(log)) {
  fireOnFallingSignOnly(*this);
}

SimTK::Real PitchWitness::getValue(const SimTK::State& state) const {
  if (memory_.mode(state) != ControllerMode::Riding) return 1.0;
  return settings_.pitchLimit - std::abs(sensors_.imu(state).pitch);
}

void PitchWitness::handleEvent(SimTK::State& state, SimTK::Real, bool&) const {
  const double pitch = sensors_.imu(state).pitch;
  trip(memory_, state, *log_,
       {state.getTime(), "safety_trigger_pitch", pitch * 180 / SimTK::Pi,
        fmt::format("chassis pitch {:.2f}° passed the {:.1f}° limit; braking", pitch * 180 / SimTK::Pi,
                    settings_.pitchLimit * 180 / SimTK::Pi)});
}

}  // namespace ridersim

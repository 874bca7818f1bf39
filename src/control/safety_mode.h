#pragma once
// SafetyMode: the base of every safety mode, a Simbody PeriodicEventHandler at the controller's
// samples that watches a signal and, when it trips, takes one of the vehicle's safety actions through
// the controller's memory and logs the event.
//
// A new mode is one subclass (its trigger in handleEvent, calling act() when it trips) plus its spec
// (scenario/scenario.h, SafetySpec) and the line in prepare_run.cpp that adds it (src/control/README.md, "Adding a safety
// mode"). The controller carries the actions out (balance_controller.h); the recorder and the summary
// ask ControllerMemory::safetyActive() and read the event log, so neither changes for a new mode.
//
// Register modes after the controller: a mode reads the sample's state as the controller left it, and
// its action takes effect from the controller's next sample (1 ms later), as on a vehicle whose
// detector runs beside the controller.

#include <algorithm>
#include <memory>
#include <string>

#include "control/controller_memory.h"
#include "control/event_log.h"
#include "control/safety_action.h"
#include "core/named_enum.h"
#include "core/simbody.h"

namespace ridersim::control {

class SafetyMode : public SimTK::PeriodicEventHandler {
 protected:
  SafetyMode(const ControllerMemory& memory, double period, std::shared_ptr<EventLog> log)
      : SimTK::PeriodicEventHandler(period), memory_(memory), log_(std::move(log)) {}

  /// Logs the trip (at `time`, the crossing) and takes `action` at the state's time with the event's
  /// `value` (SpeedCap: the cap [m/s]; TiltBack: the pitch [rad]; ControlledShutdown: the time to rest
  /// [s]). An action never weakens one already taken: braking does not restart, and a shutdown stays a
  /// shutdown.
  void act(SimTK::State& state, SafetyAction action, double time, RunEventKind kind, double value,
           std::string detail) const {
    act(state, action, RunEvent{time, kind, value, std::move(detail)});
  }
  /// The same with the event spelt out.
  void act(SimTK::State& state, SafetyAction action, RunEvent event) const {
    event.detail += "; action: " + std::string(nameOf(action));
    const double value = event.value;
    log_->add(std::move(event));
    const ControllerMode mode = memory_.mode(state);
    switch (action) {
      case SafetyAction::BrakeToStop:
        if (mode == ControllerMode::Riding) memory_.startBraking(state);
        break;
      case SafetyAction::Shutdown:
        memory_.setMode(state, ControllerMode::Shutdown);
        break;
      case SafetyAction::SpeedCap:
        memory_.setSpeedCap(state, std::min(memory_.speedCap(state), value));
        break;
      case SafetyAction::TiltBack:
        if (mode == ControllerMode::Riding) memory_.setPitchReference(state, value);
        break;
      case SafetyAction::ControlledShutdown:
        if (mode == ControllerMode::Riding) memory_.startBraking(state, value);
        break;
    }
  }

  const ControllerMemory& memory() const { return memory_; }
  EventLog& log() const { return *log_; }

 private:
  ControllerMemory memory_;
  std::shared_ptr<EventLog> log_;
};

}  // namespace ridersim::control

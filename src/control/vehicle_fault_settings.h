#pragma once
// What a vehicle fault does (control/vehicle_fault.h), in a header of its own: the balance controller
// (control/balance_controller.h, no Simbody) takes its hold at rest from here.

#include "control/safety_action.h"
#include "core/fields.h"

namespace ridersim::control {

/// A scenario's `safety.fault`; none unless given.
struct VehicleFaultSettings {
  double time = 0;                                          ///< when the fault is raised [s]
  SafetyAction action = SafetyAction::ControlledShutdown;   ///< what the vehicle does
  double stopWithin = 5;   ///< controlled shutdown: at rest this long after the fault [s]
  double holdAtRest = 2;   ///< ... held there, then the motors off [s] (the balance controller's hold)
  /// The braking is planned to end this much before `stopWithin`: the balanced vehicle comes to rest a
  /// little after its speed reference (0.12 s in scenario A from 1.8 m/s) [s].
  double restMargin = 0.5;
  bool enabled = false;    ///< whether the run raises a fault at all (a file's `fault` section: yes)
  /// The latest `time_s`: the run's duration, which the scenario sets before its fields are read (the
  /// longest run when the scenario's duration is not known) [s].
  double latestTime = 3600;

  /// The braking profile planned to end this long after the fault [s].
  double brakingTime() const { return stopWithin - restMargin; }

  template <class V>
  void fields(V& v) {
    using fields::Info;
    using yaml::Range;
    v.number(Info{"time_s", "when the fault is raised, within the run"}.in("s").within(Range::closed(0, latestTime)).mustGive(), time);
    v.choice(Info{"action", "what the vehicle does (brake_to_stop, controlled_shutdown or shutdown)"}, action);
    v.number(Info{"stop_within_s", "controlled shutdown: at rest within"}.in("s").within(Range::closed(0.1, 600)),
             stopWithin);
    v.number(Info{"hold_at_rest_s", "... held at rest this long, then the motors off"}.in("s")
                 .within(Range::closed(0, 600)), holdAtRest);
    v.number(Info{"rest_margin_s", "the braking is planned to end this much before stop_within_s"}.in("s")
                 .within(Range::closed(0, 60)), restMargin);
  }
};

}  // namespace ridersim::control

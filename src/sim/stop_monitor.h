#pragma once
// StopMonitor: where a braked vehicle came to rest and whether it stayed there, at the controller's
// samples, from the ground truth (the axle midpoint on the ground), for the summary.
//
// One source for the stop: the controller enters Stopped (and logs `stopped`) at the sample where the
// braked vehicle's measured speed falls below the stop speed; this monitor, registered after the
// controller, sees that mode at the same sample, so summary.json's stop time is the event's time.
// After the stop it keeps the largest distance from the stop point (in the first `holdWindow` seconds
// and over the rest of the run) and the last position. From the braking start it keeps the furthest
// progress along the heading then: the roll-back is how far the last position is behind it (a braked
// vehicle that leans back must move its wheels back under itself to stand up: src/control/README.md, "A real stop").
// The first rest is earlier than the stop when the controller waits for its braking profile to end:
// the first sample after the braking start where the ground-truth speed is below the stop speed.
// From there the monitor keeps how far the vehicle moved on (either way) and how far it rolled back
// behind that point along the braking heading: a stop is a stop when both stay small.

#include <optional>

#include "control/controller_memory.h"
#include "core/fields.h"
#include "core/simbody.h"
#include "model/rig.h"
#include "sim/run_monitor.h"

namespace ridersim::sim {

struct StopRecord {
  bool braking = false;
  double brakingStartTime = 0;     ///< [s] first sample in the safety state
  SimTK::Vec3 brakingStart{0};     ///< axle midpoint on the ground [m]
  bool stopped = false;
  double stopTime = 0;             ///< [s]
  SimTK::Vec3 stopPoint{0};        ///< [m]
  SimTK::Vec3 heading{1, 0, 0};    ///< forward on the ground at the stop
  double stoppingDistance = 0;     ///< braking start to the stop point [m]
  double maxExcursionInWindow = 0; ///< largest distance from the stop point within holdWindow of the stop [m]
  double maxExcursion = 0;         ///< ... over the rest of the run [m]
  double observedAfterStop = 0;    ///< [s] simulated after the stop
  SimTK::Vec3 last{0};             ///< the last sample's position [m]
  double restDistance = 0;         ///< braking start to the last position [m]
  SimTK::Vec3 brakingHeading{1, 0, 0};  ///< forward on the ground at the braking start
  double furthest = 0;             ///< the furthest progress along brakingHeading since the braking start [m]
  /// How far back from its furthest point the vehicle is at the last sample, along brakingHeading
  /// (>= 0): the roll-back while the vehicle stands up again at the end of braking and after [m].
  double rollBack = 0;
  bool rested = false;              ///< the speed fell below the stop speed after the braking start
  double firstRestTime = 0;         ///< [s]
  SimTK::Vec3 firstRestPoint{0};    ///< [m]
  double maxFromFirstRest = 0;      ///< the largest distance from the first rest point since [m]
  double maxBehindFirstRest = 0;    ///< the furthest behind it along brakingHeading since (>= 0) [m]
};

/// Where the braked vehicle's speed first fell below the stop speed, and how still it stayed.
struct FirstRest {
  double time = 0, maxDistance = 0, rollBack = 0;

  template <class V>
  void fields(V& v) {
    v.number(fields::Info{"time_s", "when the braked vehicle's speed first fell below the stop speed"}.column(120, "first_rest_time_s"),
             time);
    v.number({"max_distance_m", "the largest distance from that point afterwards"}, maxDistance);
    v.number(fields::Info{"roll_back_m", "the furthest behind it along the braking heading afterwards"}.column(120, "roll_back_from_first_rest_m"),
             rollBack);
  }
};

/// What summary.json's safety section says of the stop, once the vehicle came to rest.
struct StopHold {
  double stopTime = 0, stoppingDistance = 0, maxExcursion = 0;
  double holdCheck = 0, holdTolerance = 0, observedAfterStop = 0, maxExcursionInCheck = 0;
  bool held = false;  ///< observed for the whole check and never further than the tolerance from the stop point

  template <class V>
  void fields(V& v) {
    v.number(fields::Info{"stop_time_s", "when the braked vehicle came to rest (the stopped event)"}.column(31),
             stopTime);
    v.number(fields::Info{"stopping_distance_m", "from the braking start to the stop point"}.column(31),
             stoppingDistance);
    v.number({"max_distance_from_stop_m", "the largest distance from the stop point after the stop"}, maxExcursion);
    v.number({"hold_check_s", "how long after the stop the hold is checked"}, holdCheck);
    v.number({"hold_tolerance_m", "how far from the stop point a held vehicle may move"}, holdTolerance);
    v.number({"observed_after_stop_s", "simulated after the stop"}, observedAfterStop);
    v.number(fields::Info{"max_distance_from_stop_in_check_m", "the largest distance from the stop point in the check"}
                 .column(33),
             maxExcursionInCheck);
    v.flag({"held", "stayed within the tolerance for the whole check"}, held);
  }
};

/// The braking and the stop, as the monitor saw them.
struct StopResult {
  double brakingStartTime = 0, brakingDeceleration = 0;
  bool stopped = false;
  double restDistance = 0, furthest = 0, rollBack = 0;
  std::optional<StopHold> hold;  ///< empty: never came to rest
  std::optional<FirstRest> firstRest;  ///< empty: its speed never fell below the stop speed

  template <class V>
  void fields(V& v) {
    v.number({"braking_start_time_s", "the first sample in the safety state"}, brakingStartTime);
    v.number({"braking_deceleration_m_per_s2", "the deceleration the braking asks"}, brakingDeceleration);
    v.flag({"stopped", "the braked vehicle came to rest"}, stopped);
    v.number(fields::Info{"distance_to_final_rest_m", "from the braking start to the last position"}.column(32),
             restDistance);
    v.number({"furthest_progress_m", "the furthest progress along the braking heading"}, furthest);
    v.number(fields::Info{"roll_back_m", "how far the last position is behind the furthest progress"}.column(32),
             rollBack);
    v.optionalGroup({"hold", "the stop and the check that the vehicle stayed there"}, hold);
    v.optionalSection(fields::Info{"first_rest", "where its speed first fell below the stop speed"}.orAbsent(),
                      firstRest);
  }
};

/// The result of a braked run: `deceleration`, `holdCheck` [s] and `holdTolerance` [m] are the
/// scenario's safety settings the stop is judged by.
StopResult stopResultOf(const StopRecord& r, double deceleration, double holdCheck, double holdTolerance);

class StopMonitor : public SimTK::PeriodicEventHandler, public RunMonitor {
 public:
  /// `stopSpeed` [m/s]: the controller's (control/braking_settings.h), below which a vehicle is at rest.
  StopMonitor(const model::Rig& rig, const control::ControllerMemory& memory, double period, double holdWindow,
              double stopSpeed);
  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;
  /// Takes the sample `state` (realized to Position at least).
  void observe(const SimTK::State& state) const;
  const StopRecord& record() const { return record_; }
  /// safety.stop, judged by the scenario's safety settings, and a scripted shutdown's time to rest.
  void writeResults(RunResults& results, const PreparedRun& run, RunStatus status) const override;

 private:
  /// The first rest and the motion since, at the sample `s` with the axle midpoint at `p` on the ground.
  void observeRest(const SimTK::State& s, const SimTK::Vec3& p) const;

  const model::Rig& rig_;
  control::ControllerMemory memory_;
  double holdWindow_;
  double stopSpeed_;
  mutable StopRecord record_;
};

}  // namespace ridersim::sim

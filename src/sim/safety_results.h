#pragma once
// The safety section of a run's results (sim/run_results.h): the safety detector's settings and
// triggers, every panic detector's record, the pitch-limit shutdown, the braking and the stop, the
// speed limiter and a scripted fault, each declared once (core/fields.h).

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "control/panic_detectors.h"
#include "core/run_event_kind.h"
#include "control/safety_action.h"
#include "core/fields.h"
#include "core/units.h"
#include "sim/stop_monitor.h"

namespace ridersim::sim {

/// One panic detector's threshold, peak statistic and the time it would have fired (empty: never),
/// whether it acted or not (control/panic_detectors.h): the trade-off over thresholds without rerunning.
struct PanicDetectorResult {
  std::string unit;  ///< the detector's unit, in its keys ("N", "share_of_standing", "N_per_s")
  double threshold = 0;
  std::optional<double> peak;  ///< empty: no sample
  bool wouldFire = false;
  std::optional<double> fireTime;
  template <class V>
  void fields(V& v) {
    v.number({"threshold_" + unit, "the detector's threshold"}, threshold);
    v.optionalNumber(fields::Info{"peak_" + unit, "the largest statistic"}.column(), peak);
    v.flag({"would_fire", "the statistic crossed the threshold"}, wouldFire);
    v.optionalNumber(fields::Info{"would_fire_time_s", "when it would have fired"}.orAbsent().column(), fireTime);
  }
};

/// The first safety trigger, in kSafetyTriggers' order.
/// Each detector's unit, in its keys (control/panic_detectors.h's statistics), in kPanicDetectors order.
inline constexpr const char* kPanicDetectorUnits[] = {"N", "share_of_standing", "N_per_s"};

using PanicDetectorResults = std::vector<std::pair<std::string, PanicDetectorResult>>;

/// One empty result per panic detector, by name, in kPanicDetectors order.
inline PanicDetectorResults panicDetectorSlots() {
  PanicDetectorResults out;
  for (control::PanicDetectorKind k : control::kPanicDetectors)
    out.push_back(
        {std::string(nameOf(k)), PanicDetectorResult{kPanicDetectorUnits[static_cast<int>(k)], 0, {}, false, {}}});
  return out;
}

struct SafetyTrigger {
  RunEventKind event = RunEventKind::SafetyTriggerPlatformForce;
  double time = 0, value = 0;
  template <class V>
  void fields(V& v) {
    v.choice(fields::Info{"trigger_event", "the first trigger's event"}.column(), event);
    v.number(fields::Info{"trigger_time_s", "its time"}.column(), time);
    v.number({"trigger_value", "its value, in the unit its event gives"}, value);
  }
};

struct PitchShutdown {
  bool shutdown = true;
  double time = 0, pitch = 0;  ///< the event's value
  template <class V>
  void fields(V& v) {
    v.flag({"shutdown", "the chassis pitched back past the shutdown limit"}, shutdown);
    v.number({"shutdown_time_s", "when"}, time);
    v.number({"shutdown_pitch_deg", "the pitch then"}, pitch);
  }
};

struct BrakingPitch {
  double maxAbsPitch = 0, limit = 0;
  bool withinLimit = false;
  template <class V>
  void fields(V& v) {
    v.number(fields::Info{"max_abs_pitch_while_braking_deg", "from the safety trigger on"}
                 .out("deg", units::kDegreesPerRadian)
                 .column(30),
             maxAbsPitch);
    v.number(fields::Info{"max_braking_pitch_deg", "the limit"}.out("deg", units::kDegreesPerRadian), limit);
    v.flag({"braking_pitch_within_limit", "the pitch stayed within it"}, withinLimit);
  }
};

/// After the platform first tilted back: how far over its limit the speed went.
struct TiltedFigures {
  double firstTime = 0, maxSpeed = 0, overLimit = 0;  ///< overLimit: max speed / limit - 1
  template <class V>
  void fields(V& v) {
    v.number({"first_tilt_time_s", "when the platform first tilted back"}, firstTime);
    v.number({"max_speed_since_first_tilt_m_per_s", "the highest forward speed since"}, maxSpeed);
    v.number(fields::Info{"max_speed_over_limit_percent", "... over the limit"}.out("%", 100), overLimit);
  }
};

/// The speed limiter (control/speed_limiter.h).
struct TiltBackResult {
  double speedLimit = 0, maxTilt = 0;
  bool tilted = false;
  std::optional<TiltedFigures> figures;
  template <class V>
  void fields(V& v) {
    v.number({"speed_limit_m_per_s", "the speed limit"}, speedLimit);
    v.flag({"tilted", "the platform tilted back"}, tilted);
    v.number(fields::Info{"max_tilt_deg", "the deepest tilt, back positive"}.out("deg", units::kDegreesPerRadian),
             maxTilt);
    v.optionalGroup({"tilted_figures", "after the first tilt"}, figures);
  }
};

struct AtRest {
  double timeToRest = 0;
  bool withinTime = false;
  template <class V>
  void fields(V& v) {
    v.number({"time_to_rest_s", "from the fault to rest"}, timeToRest);
    v.flag({"at_rest_within_time", "at rest within the time asked"}, withinTime);
  }
};

/// A controlled shutdown: whether it came to rest within its time and switched the motors off.
struct ShutdownResult {
  double stopWithin = 0, holdAtRest = 0, restMargin = 0;
  std::optional<AtRest> atRest;  ///< empty: never at rest
  std::optional<double> poweredOff;
  template <class V>
  void fields(V& v) {
    v.number({"stop_within_s", "at rest within"}, stopWithin);
    v.number({"hold_at_rest_s", "held there, then the motors off"}, holdAtRest);
    v.number({"rest_margin_s", "the braking ends this much before"}, restMargin);
    v.optionalGroup({"at_rest", "the vehicle came to rest"}, atRest);
    v.optionalNumber(fields::Info{"powered_off_time_s", "when the motors were switched off"}.orAbsent(), poweredOff);
  }
};

/// A scripted vehicle fault: when, and what the vehicle did.
struct FaultResult {
  double time = 0;
  control::SafetyAction action = control::SafetyAction::ControlledShutdown;
  std::optional<ShutdownResult> shutdown;  ///< a controlled shutdown's figures
  template <class V>
  void fields(V& v) {
    v.number({"time_s", "when the fault happens"}, time);
    v.choice({"action", "what the vehicle does"}, action);
    v.optionalGroup({"shutdown", "a controlled shutdown's figures"}, shutdown);
  }
};

struct SafetyResult {
  bool enabled = true;
  std::vector<control::PanicDetectorKind> detectors;
  double forceRiseThreshold = 0, pitchLimit = 0, staticPlatformForce = 0, peakPlatformForceRise = 0;
  PanicDetectorResults panicDetectors = panicDetectorSlots();
  bool triggered = false;
  std::optional<SafetyTrigger> trigger;
  std::optional<PitchShutdown> shutdown;
  std::optional<BrakingPitch> braking;
  std::optional<StopResult> stop;
  std::optional<TiltBackResult> tiltBack;
  std::optional<FaultResult> fault;
  template <class V>
  void fields(V& v) {
    v.optionalGroup(fields::Info{"trigger", "the first trigger"}.columns(10), trigger);
    v.flag({"enabled", "safety modes act"}, enabled);
    v.choices({"detectors", "the panic detectors that brake"}, detectors);
    v.number({"force_rise_threshold_N", "the absolute detector's threshold"}, forceRiseThreshold);
    v.number(fields::Info{"pitch_limit_deg", "the safety pitch limit"}.out("deg", units::kDegreesPerRadian),
             pitchLimit);
    v.number(fields::Info{"static_platform_force_N", "standing, before any motor torque"}.column(10),
             staticPlatformForce);
    v.number(fields::Info{"peak_platform_force_rise_N", "above the static value"}.column(10), peakPlatformForceRise);
    v.sectionMap(fields::Info{"panic_detectors", "every detector, acting or not"}.columns(100), panicDetectors);
    v.flag({"triggered", "a safety trigger fired"}, triggered);
    v.optionalGroup({"pitch_shutdown", "the pitch-limit shutdown"}, shutdown);
    v.optionalGroup({"braking_pitch", "the pitch while braking"}, braking);
    v.optionalGroup({"stop", "the braking and the stop"}, stop);
    v.optionalSection(fields::Info{"tilt_back", "the speed limiter"}.orAbsent(), tiltBack);
    v.optionalSection(fields::Info{"fault", "the scripted vehicle fault"}.orAbsent(), fault);
  }
};

}  // namespace ridersim::sim

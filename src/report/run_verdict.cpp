#include "report/run_verdict.h"

#include <cmath>
#include <optional>

#include <fmt/format.h>

namespace ridersim::report {

namespace {

using nlohmann::json;

/// The number at `path` ("/safety/trigger_time_s"), if the summary has one there.
std::optional<double> number(const json& summary, const char* path) {
  const json::json_pointer p(path);
  if (!summary.contains(p) || !summary.at(p).is_number()) return std::nullopt;
  return summary.at(p).get<double>();
}

bool flag(const json& summary, const char* path) {
  const json::json_pointer p(path);
  return summary.contains(p) && summary.at(p).is_boolean() && summary.at(p).get<bool>();
}

std::string text(const json& summary, const char* path) {
  const json::json_pointer p(path);
  return summary.contains(p) && summary.at(p).is_string() ? summary.at(p).get<std::string>() : std::string();
}

/// How a trigger event reads: which detector, and its reading against its threshold.
std::string triggerDescription(const json& s) {
  const std::string event = text(s, "/safety/trigger_event");
  const double value = number(s, "/safety/trigger_value").value_or(NAN);
  if (event == "safety_trigger_platform_force")
    return fmt::format("the platform-force rise ({:.1f} N over the {:.0f} N threshold)", value,
                       number(s, "/safety/panic_detectors/absolute/threshold_N").value_or(NAN));
  if (event == "safety_trigger_platform_force_relative")
    return fmt::format("the relative platform-force rise ({:.1f} % of standing over {:.0f} %)", 100 * value,
                       100 * number(s, "/safety/panic_detectors/relative/threshold_share_of_standing").value_or(NAN));
  if (event == "safety_trigger_platform_force_rate")
    return fmt::format("the platform-force rate ({:.0f} N/s over {:.0f} N/s)", value,
                       number(s, "/safety/panic_detectors/rate/threshold_N_per_s").value_or(NAN));
  if (event == "safety_trigger_pitch")
    return fmt::format("the chassis pitch ({:.1f}° past the {:.1f}° limit)", std::abs(value),
                       number(s, "/safety/pitch_limit_deg").value_or(NAN));
  if (event == "rider_absent") return "the rider detection (rider_absent: no foot on the platform's load cells)";
  return event.empty() ? std::string("an unnamed trigger") : event;
}

/// A panic detector as the summary records it (safety.panic_detectors.<name>).
struct DetectorRecord {
  const char* name;
  const char* peakKey;
  const char* thresholdKey;
  const char* format;  ///< peak, threshold
  double scale;        ///< from the summary's unit to the printed one
};

constexpr DetectorRecord kDetectors[] = {
    {"absolute", "peak_N", "threshold_N", "peak rise {:.1f} N against {:.0f} N", 1},
    {"relative", "peak_share_of_standing", "threshold_share_of_standing", "peak rise {:.1f} % of standing against {:.0f} %", 100},
    {"rate", "peak_N_per_s", "threshold_N_per_s", "peak rate {:.0f} N/s against {:.0f} N/s", 1},
};

bool acting(const json& s, const char* name) {
  const json::json_pointer p("/safety/detectors");
  if (!s.contains(p) || !s.at(p).is_array()) return false;
  for (const json& d : s.at(p))
    if (d.is_string() && d.get<std::string>() == name) return true;
  return false;
}

/// Each acting detector's peak against its threshold ("absolute: peak rise 143.2 N against 150 N").
std::string missDescription(const json& s) {
  std::string parts;
  for (const DetectorRecord& d : kDetectors) {
    if (!acting(s, d.name)) continue;
    const std::string base = std::string("/safety/panic_detectors/") + d.name + "/";
    const auto peak = number(s, (base + d.peakKey).c_str()), threshold = number(s, (base + d.thresholdKey).c_str());
    if (!peak || !threshold) continue;
    parts += (parts.empty() ? "" : "; ") + std::string(d.name) + ": " +
             fmt::format(fmt::runtime(d.format), d.scale * *peak, d.scale * *threshold);
  }
  return parts;
}

/// The detectors that would have fired, acting ones or only watched ones as `acting` asks, each as
/// "<name> <verb> at <time> s", joined by "; ".
std::string firedDescription(const json& s, bool actingOnes, const char* verb) {
  std::string parts;
  for (const DetectorRecord& d : kDetectors) {
    const std::string base = std::string("/safety/panic_detectors/") + d.name + "/";
    if (acting(s, d.name) != actingOnes || !flag(s, (base + "would_fire").c_str())) continue;
    const std::optional<double> at = number(s, (base + "would_fire_time_s").c_str());
    parts += (parts.empty() ? "" : "; ") + fmt::format("{} {}", d.name, verb) +
             (at ? fmt::format(" at {:.3f} s", *at) : std::string());
  }
  return parts;
}

void addSafety(const json& s, RunVerdict& v) {
  v.safetyOn = flag(s, "/safety/enabled");
  if (!v.safetyOn) {
    v.findings.emplace_back("safety", "detector off");
    return;
  }
  v.triggered = flag(s, "/safety/triggered");
  if (!v.triggered) {
    const std::string why = missDescription(s);
    v.findings.emplace_back("safety", "NOT triggered" + (why.empty() ? std::string() : " (" + why + ")"));
    // An acting detector that tripped without braking: the product controller's obstacle gate held it
    // (control/safety_detector.h).
    const std::string held = firedDescription(s, true, "tripped");
    if (!held.empty())
      v.findings.emplace_back("gated", held + ", held by the obstacle gate (a wheel's transient or the base's jolt: "
                                      "an obstacle, not a crouch)");
    const std::string watched = firedDescription(s, false, "would have fired");
    if (!watched.empty()) v.findings.emplace_back("watched", watched + " (not acting detectors)");
    return;
  }
  v.findings.emplace_back("safety", fmt::format("TRIGGERED at {:.3f} s by {}", number(s, "/safety/trigger_time_s").value_or(NAN),
                                                triggerDescription(s)));
  if (auto rise = number(s, "/safety/peak_platform_force_rise_N"))
    v.findings.back().second += fmt::format("; peak rise {:.1f} N", *rise);
  if (auto start = number(s, "/safety/braking_start_time_s")) {
    const double pitch = number(s, "/safety/max_abs_pitch_while_braking_deg").value_or(NAN);
    const double limit = number(s, "/safety/max_braking_pitch_deg").value_or(NAN);
    // The product controller stops the vehicle alone on a planned tilt (control/riderless_stop.h),
    // not on the safety section's deceleration.
    const bool riderless = text(s, "/safety/trigger_event") == "rider_absent" &&
                           text(s, "/scenario_settings/controller/mode") == "product";
    const std::string how =
        riderless ? std::string("on the riderless stop's planned tilt")
                  : fmt::format("at {:.2g} m/s²", number(s, "/safety/braking_deceleration_m_per_s2").value_or(NAN));
    v.findings.emplace_back("braking", fmt::format("from {:.3f} s {}; pitch up to {:.1f}° against the {:.0f}° limit: {}",
                                                   *start, how, pitch, limit,
                                                   flag(s, "/safety/braking_pitch_within_limit") ? "within it" : "BEYOND it"));
  }
}

void addStop(const json& s, RunVerdict& v) {
  if (!v.triggered) return;
  if (!flag(s, "/safety/stopped")) {
    v.findings.emplace_back("stop", "the vehicle did NOT come to rest");
    return;
  }
  std::string stop = fmt::format("at {:.3f} s, {:.2f} m after the trigger", number(s, "/safety/stop_time_s").value_or(NAN),
                                 number(s, "/safety/stopping_distance_m").value_or(NAN));
  if (auto firstRest = number(s, "/safety/first_rest/time_s"))
    stop += fmt::format("; first at rest at {:.3f} s, rolled back {:.1f} cm from there", *firstRest,
                        100 * number(s, "/safety/first_rest/roll_back_m").value_or(0));
  if (auto cut = number(s, "/homologation/drive_cut_after_last_foot_s"))
    stop += fmt::format("; motors off {:.3f} s after the last foot", *cut);
  stop += flag(s, "/safety/held") ? "; held" : "; NOT held";
  v.findings.emplace_back("stop", stop);
}

void addFall(const json& s, RunVerdict& v) {
  v.fell = text(s, "/status") == "fell";
  const std::string message = text(s, "/message");
  if (v.fell)
    v.findings.emplace_back("fell", fmt::format("YES at {:.3f} s: {}", number(s, "/end_time_s").value_or(NAN), message));
  else if (text(s, "/status") == "complete")
    v.findings.emplace_back("fell", "no");
  else
    v.findings.emplace_back("ended", message.empty() ? text(s, "/status") : message);
}

void addPeaks(const json& s, RunVerdict& v) {
  std::string peaks;
  const auto add = [&](const char* path, const char* format) {
    if (auto x = number(s, path)) peaks += (peaks.empty() ? "" : ", ") + fmt::format(fmt::runtime(format), *x);
  };
  add("/peaks/max_abs_pitch_deg", "pitch {:.1f}°");
  add("/peaks/max_abs_motor_torque_Nm", "motor torque {:.2f} N·m");
  add("/peaks/max_abs_wheel_slip_m_s", "wheel slip {:.3f} m/s");
  add("/peaks/max_friction_use", "friction use {:.2f}");
  add("/peaks/main_joints/knee/max_moment_Nm", "knee moment {:.1f} N·m");
  add("/driver_interface/max_hand_load_N", "hand load {:.1f} N");
  if (!peaks.empty()) v.findings.emplace_back("peaks", peaks);
}

/// The type-approval element's verdict (summary `homologation`, present when the scenario is judged
/// as one): PASSED or FAILED with what failed, and each measure against its limit, so that a failure
/// reads with its size ("slip 0.809 m/s against 0.5").
void addHomologation(const json& s, RunVerdict& v) {
  const json::json_pointer passedKey("/homologation/passed");
  if (!s.contains(passedKey) || !s.at(passedKey).is_boolean()) return;
  std::string measures;
  const auto add = [&](const std::string& part) { measures += (measures.empty() ? "" : "; ") + part; };
  const auto limit = [&](const char* key) { return number(s, (std::string("/homologation/limits/") + key).c_str()).value_or(NAN); };
  if (auto slip = number(s, "/homologation/max_slip_m_s"))
    add(fmt::format("slip {:.3f} m/s against {:.2g}", *slip, limit("max_slip_m_per_s")));
  if (auto landing = number(s, "/homologation/max_slip_after_landing_m_s"))
    add(fmt::format("after landing {:.3f} m/s against {:.2g}", *landing, limit("max_slip_after_landing_m_per_s")));
  if (auto braking = number(s, "/homologation/max_braking_slip_m_s"))
    add(fmt::format("while braking {:.3f} m/s against {:.2g}", *braking, limit("max_slip_m_per_s")));
  if (number(s, "/homologation/last_foot_off_s")) {
    if (auto cut = number(s, "/homologation/drive_cut_after_last_foot_s"))
      add(fmt::format("drive cut {:.3f} s after the last foot against {:.2g} s", *cut, limit("max_drive_cut_s")));
    else
      add("drive never cut after the last foot");
    if (auto moved = number(s, "/homologation/max_distance_from_first_rest_m"))
      add(fmt::format("{:.1f} cm from the first rest against {:.2g} cm", 100 * *moved, 100 * limit("max_distance_from_rest_m")));
    if (auto saturated = number(s, "/homologation/motor_saturated_share_before_rider_absent"))
      add(fmt::format("motors saturated in {:.0f} % of the samples before rider_absent", 100 * *saturated));
  }
  std::string failures;
  if (s.at(json::json_pointer("/homologation")).contains("failures"))
    for (const json& f : s.at(json::json_pointer("/homologation/failures")))
      if (f.is_string()) failures += (failures.empty() ? "" : ", ") + f.get<std::string>();
  const bool passed = s.at(passedKey).get<bool>();
  v.findings.emplace_back("track", fmt::format("{} the type-approval element{}{}", passed ? "PASSED" : "FAILED",
                                               failures.empty() ? "" : " (" + failures + ")",
                                               measures.empty() ? "" : ": " + measures));
}

}  // namespace

RunVerdict verdictOf(const json& summary) {
  RunVerdict v;
  v.headline = fmt::format("{}: {}", text(summary, "/scenario"), text(summary, "/status"));
  if (auto end = number(summary, "/end_time_s")) v.headline += fmt::format(", {:.3f} s simulated", *end);
  if (summary.contains("safety")) {
    addSafety(summary, v);
    addStop(summary, v);
  }
  addFall(summary, v);
  addHomologation(summary, v);
  addPeaks(summary, v);
  return v;
}

std::string formatVerdict(const RunVerdict& verdict) {
  std::string out = verdict.headline + "\n";
  for (const auto& [label, finding] : verdict.findings) out += fmt::format("  {:<8} {}\n", label + ":", finding);
  return out;
}

}  // namespace ridersim::report

#include "study/run_row.h"

#include <algorithm>
#include <functional>
#include <optional>

#include "report/csv_writer.h"

namespace ridersim::study {

namespace {

using Json = nlohmann::json;

constexpr double kGravity = 9.81;  // [m/s²], the hands' share of body weight

/// The joints whose peaks a study reports, both sides taken together where there are two.
const std::vector<std::string>& mainJoints() {
  static const std::vector<std::string> joints{"ankle", "knee", "hip", "shoulder", "elbow", "neck"};
  return joints;
}

/// A number at `path` ("safety/trigger_time_s"), if the summary has one.
std::optional<double> numberAt(const Json& j, const std::string& path) {
  const Json::json_pointer pointer("/" + path);
  if (!j.contains(pointer) || !j.at(pointer).is_number()) return std::nullopt;
  return j.at(pointer).get<double>();
}

std::string text(std::optional<double> value) { return value ? report::formatNumber(*value) : std::string(); }

/// The larger of the joint's sides (or the joint itself when unpaired), force or moment.
std::optional<double> jointPeak(const Json& summary, const std::string& joint, const char* what) {
  const Json::json_pointer loads("/peaks/joint_loads");
  if (!summary.contains(loads)) return std::nullopt;
  std::optional<double> peak;
  for (const std::string& key : {joint, joint + "_left", joint + "_right"})
    if (const auto v = numberAt(summary, "peaks/joint_loads/" + key + "/" + what)) peak = std::max(peak.value_or(*v), *v);
  return peak;
}

/// Column name and how to read it from a summary.
struct Metric {
  std::string column;
  std::function<std::string(const Json&)> read;
};

Metric number(const std::string& column, const std::string& path) {
  return {column, [path](const Json& s) { return text(numberAt(s, path)); }};
}

/// A text at `path`, or the empty text.
Metric word(const std::string& column, const std::string& path) {
  return {column, [path](const Json& s) {
            const Json::json_pointer pointer("/" + path);
            return s.contains(pointer) && s.at(pointer).is_string() ? s.at(pointer).get<std::string>() : std::string();
          }};
}

const std::vector<Metric>& metrics() {
  static const std::vector<Metric> m = [] {
    std::vector<Metric> v{
        {"trigger_event",
         [](const Json& s) { return s.contains("/safety/trigger_event"_json_pointer) ? s["safety"]["trigger_event"].get<std::string>() : ""; }},
        number("trigger_time_s", "safety/trigger_time_s"),
        number("static_platform_force_N", "safety/static_platform_force_N"),
        number("peak_platform_force_rise_N", "safety/peak_platform_force_rise_N"),
        number("max_abs_pitch_deg", "peaks/max_abs_pitch_deg"),
        number("max_abs_pitch_while_braking_deg", "safety/max_abs_pitch_while_braking_deg"),
        number("stop_time_s", "safety/stop_time_s"),
        number("stopping_distance_m", "safety/stopping_distance_m"),
        number("distance_to_final_rest_m", "safety/distance_to_final_rest_m"),
        number("roll_back_m", "safety/roll_back_m"),
        number("max_distance_from_stop_in_check_m", "safety/max_distance_from_stop_in_check_m"),
        number("max_abs_motor_torque_Nm", "peaks/max_abs_motor_torque_Nm"),
        number("motor_saturated_fraction", "peaks/motor_saturated_fraction"),
        number("min_tire_load_N", "peaks/min_tire_load_N"),
        number("driver_mass_kg", "driver/mass_kg"),
        {"max_hand_load_share_bw",
         [](const Json& s) {
           const auto load = numberAt(s, "driver_interface/max_hand_load_N");
           const auto mass = numberAt(s, "driver/mass_kg");
           return load && mass && *mass > 0 ? report::formatNumber(*load / (*mass * kGravity)) : std::string();
         }},
    };
    // The ground (issue 15): the grip used and the yaw, and the first step or pothole's outcome.
    for (const char* key : {"max_friction_use", "max_abs_yaw_deg", "max_abs_wheel_slip_m_s"})
      v.push_back(number(key, std::string("peaks/") + key));
    v.push_back(word("obstacle_outcome", "ground/features/0/outcome"));
    v.push_back(number("obstacle_airborne_s", "ground/features/0/airborne_s"));
    v.push_back(number("obstacle_peak_wheel_load_N", "ground/features/0/peak_wheel_load_N"));
    // The first push or gust's response (summary.json's disturbances.forces[0].response): how far a
    // disturbance takes the vehicle and how long it takes to settle, over riders or parameters.
    for (const char* key : {"peak_pitch_change_deg", "travel_m", "peak_speed_change_m_per_s", "settling_time_s"})
      v.push_back(number(std::string("disturbance_") + key, std::string("disturbances/forces/0/response/") + key));
    // Every panic detector's peak statistic and would-fire time, acting or not (summary.json's
    // safety.panic_detectors): the trade-off curve over thresholds comes from these columns.
    for (const auto& [detector, unit] : {std::pair<std::string, std::string>{"absolute", "N"},
                                         {"relative", "share_of_standing"}, {"rate", "N_per_s"}}) {
      const std::string at = "safety/panic_detectors/" + detector + "/";
      v.push_back(number(detector + "_peak_" + unit, at + "peak_" + unit));
      v.push_back(number(detector + "_would_fire_time_s", at + "would_fire_time_s"));
    }
    for (const std::string& joint : mainJoints()) {
      v.push_back({"max_" + joint + "_force_N", [joint](const Json& s) { return text(jointPeak(s, joint, "max_force_N")); }});
      v.push_back({"max_" + joint + "_moment_Nm", [joint](const Json& s) { return text(jointPeak(s, joint, "max_moment_Nm")); }});
    }
    return v;
  }();
  return m;
}

}  // namespace

const std::vector<std::string>& metricColumns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c{"status", "message"};
    for (const Metric& m : metrics()) c.push_back(m.column);
    c.push_back("wall_time_s");
    return c;
  }();
  return columns;
}

std::vector<std::string> metricValues(const std::string& status, const std::string& message, const Json& summary,
                                      double wallTime) {
  std::vector<std::string> values{status, message};
  for (const Metric& m : metrics()) values.push_back(summary.is_object() ? m.read(summary) : std::string());
  values.push_back(report::formatNumber(wallTime));
  return values;
}

}  // namespace ridersim::study

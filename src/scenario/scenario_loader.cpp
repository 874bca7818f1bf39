#include "scenario/scenario_loader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "anthropometry/scaling.h"
#include "anthropometry/yaml_vec3.h"
#include "core/paths.h"
#include "core/units.h"
#include "core/utf8.h"
#include "core/yaml_reader.h"
#include "render/camera.h"

namespace ridersim {

namespace {

namespace fs = std::filesystem;
using yaml::Node;
using yaml::Range;

/// Units of one kind of reference profile, as they appear in its keys.
struct ProfileUnits {
  std::string value;  ///< key suffix of a value, e.g. "m_per_s"
  std::string rate;   ///< key suffix of a rate of change, e.g. "m_per_s2"
  std::string table;  ///< key of a table's values, e.g. "speed_m_per_s"
  double toSI;        ///< value unit -> SI
  double limit;       ///< largest |value| accepted, in file units
  double rateLimit;   ///< largest rate of change accepted, in file units (a step is the way to jump)
};

const ProfileUnits kSpeedUnits{"m_per_s", "m_per_s2", "speed_m_per_s", 1.0, 10.0, 100.0};
const ProfileUnits kYawUnits{"deg_per_s", "deg_per_s2", "yaw_rate_deg_per_s", units::kDegree, 360.0, 10000.0};

/// A segment's duration [s]: from a millisecond (the controller's period) to an hour (the longest run).
const Range kSegmentDuration = Range::closed(1e-3, 3600);
/// Table times [s]: within the longest run, at least a millisecond apart.
const Range kTableTime = Range::closed(0, 3600);
constexpr double kMinTableStep = 1e-3;
/// Most pictures a run draws (snapshot times and every_s, times the views): each takes about a second.
constexpr double kMaxSnapshots = 1000;
/// Most frames of a frame sequence.
constexpr double kMaxFrames = 20000;
/// Most frames of a film: an hour at 25 frames per second. Each frame is drawn and encoded (0.1-0.2 s
/// at 640x360 on two busy cores), so such a film takes hours, but only the MP4 grows on disk.
constexpr double kMaxVideoFrames = 90000;
/// Highest film frame rate [1/s]: beyond what players show.
constexpr double kMaxVideoFps = 120;
/// Largest film frame [px]: 4K UHD.
constexpr double kMaxVideoWidth = 3840, kMaxVideoHeight = 2160;

/// Most recorded samples (duration × outputs.rate_Hz): states.csv stays below the 2 GiB that
/// `ridersim render` reads back (core/input_file.h): an hour at the default 200 Hz is 720 000.
constexpr double kMaxSamples = 1e6;

void readProfileSegment(const Node& item, const ProfileUnits& u, ReferenceProfile& profile) {
  const std::vector<std::string> types{"hold", "ramp", "step", "table"};
  if (!item.isMap() || item.size() != 1) {
    item.error("expected one segment written as a map with one key: hold, ramp, step or table");
    return;
  }
  item.onlyKeys(types);
  const std::string type = item.keys().front();
  const Node p = item.child(type);
  const Range values = Range::closed(-u.limit, u.limit);
  const std::string to = "to_" + u.value, rate = "rate_" + u.rate;
  if (type == "hold") {
    p.onlyKeys({"duration_s"});
    const double d = p.number("duration_s", kSegmentDuration);
    if (std::isfinite(d)) profile.hold(d);
  } else if (type == "ramp") {
    p.onlyKeys({to, rate, "duration_s"});
    const double target = p.number(to, values, u.toSI);
    if (p.has(rate) == p.has("duration_s")) {
      p.error(fmt::format("give exactly one of '{}' and 'duration_s'", rate));
      return;
    }
    if (p.has(rate)) {
      const double r = p.number(rate, Range::closed(1e-3, u.rateLimit), u.toSI);
      if (std::isfinite(target + r)) profile.rampAtRate(target, r);
    } else {
      const double d = p.number("duration_s", kSegmentDuration);
      if (std::isfinite(target + d)) profile.rampOver(target, d);
    }
  } else if (type == "step") {
    p.onlyKeys({to});
    const double target = p.number(to, values, u.toSI);
    if (std::isfinite(target)) profile.step(target);
  } else if (type == "table") {
    p.onlyKeys({"time_s", u.table});
    const std::vector<double> t = p.numbers("time_s", kTableTime);
    const std::vector<double> v = p.numbers(u.table, values, u.toSI);
    if (t.size() != v.size() || t.size() < 2) {
      p.error(fmt::format("time_s and {} need the same number (>= 2) of entries", u.table));
      return;
    }
    for (std::size_t i = 0; i < t.size(); ++i)
      if (!std::isfinite(t[i] + v[i])) return;  // reported
    for (std::size_t i = 1; i < t.size(); ++i)
      if (!(t[i] >= t[i - 1] + kMinTableStep)) {
        p.errorAt("time_s", fmt::format("times must increase by at least {:g} s: entry {} ({:g} s) follows {:g} s",
                                        kMinTableStep, i, t[i], t[i - 1]));
        return;
      }
    if (t.front() != 0.0) {
      p.errorAt("time_s", "must start at 0 (time from the start of the table)");
      return;
    }
    profile.table(t, v);
  }
}

ReferenceProfile readProfile(const Node& list, const ProfileUnits& u, double initial) {
  ReferenceProfile profile(initial);
  if (!list.isSequence()) {
    list.error("expected a list of segments (hold, ramp, step, table)");
    return profile;
  }
  for (std::size_t i = 0; i < list.size(); ++i) readProfileSegment(list.element(i), u, profile);
  return profile;
}

SubjectSpec readSubject(const Node& n) {
  n.onlyKeys({"height_m", "mass_kg", "sex", "table"});
  SubjectSpec s;
  s.height = n.number("height_m", Range::closed(0.5, 2.5));
  s.mass = n.number("mass_kg", Range::closed(10, 300));
  s.sex = n.choiceOr("sex", s.sex, {"male", "female"});
  s.table = n.choiceOr("table", s.table, anthropometry::knownTables());
  if (std::isfinite(s.height) && std::isfinite(s.mass)) {
    // Height and mass each in range can still make no human (BMI); reported here, with the file's
    // line, rather than when the model is built.
    anthropometry::Subject subject;
    subject.height = s.height;
    subject.mass = s.mass;
    try {
      anthropometry::checkSubject(subject, "height_m", "mass_kg");
    } catch (const InputError& e) {
      for (const Diagnostic& d : e.diagnostics()) n.errorAt(d.key, d.message);
    }
  }
  return s;
}

DriverSpec readDriver(const Node& n, const std::string& file) {
  n.onlyKeys({"model", "motion", "posture", "joints", "interface", "hand_load_percent_bw", "stiffness_scale",
              "damping_scale", "step_off"});
  DriverSpec d;
  const std::pair<const char*, std::string*> files[] = {
      {"posture", &d.postureFile}, {"joints", &d.jointsFile}, {"interface", &d.interfaceFile}};
  for (const auto& [key, path] : files) {
    *path = n.has(key) ? resolveBeside(file, n.text(key)) : dataPath(fmt::format("bodies/driver-{}.yaml", key));
    if (n.has(key)) n.checkFileAt(key, *path);
  }
  if (n.has("hand_load_percent_bw")) {
    const Node h = n.child("hand_load_percent_bw");
    h.onlyKeys({"down", "forward"});
    if (h.has("down")) d.handLoadDown = h.number("down", Range::closed(0, 30), 0.01);
    if (h.has("forward")) d.handLoadForward = h.number("forward", Range::closed(-10, 10), 0.01);
  }
  // Sensitivity to what is not known about a person: every joint, sway and grip stiffness (damping)
  // of the files times this factor.
  d.stiffnessScale = n.numberOr("stiffness_scale", d.stiffnessScale, Range::closed(0.1, 10));
  d.dampingScale = n.numberOr("damping_scale", d.dampingScale, Range::closed(0.1, 10));
  d.model = n.choiceOr("model", d.model);
  d.motionFile = resolveBeside(file, n.textOr("motion", ""));
  if (d.model == DriverKind::Segmented && d.motionFile.empty())
    n.errorAt("motion", "a segmented driver needs a motion file (e.g. ../motions/still.yaml)");
  if (d.model == DriverKind::Rigid && n.has("motion"))
    n.warningAt("motion", "a rigid driver does not move: the motion file is ignored");
  n.checkFileAt("motion", d.motionFile);
  return d;
}

/// driver.step_off (driver/step_off_spec.h), on the driver node `d`: both feet leave within the run.
std::optional<driver::StepOffSpec> readStepOff(const Node& d, DriverKind model, double duration) {
  if (!d.has("step_off")) return std::nullopt;
  if (model == DriverKind::Rigid) {
    d.errorAt("step_off", "a rigid driver is welded to the chassis and cannot step off: use model: segmented");
    return std::nullopt;
  }
  const Node n = d.child("step_off");
  n.onlyKeys({"time_s", "second_foot_after_s", "step_back_m", "step_duration_s", "support_stiffness_N_per_m",
              "support_damping_N_s_per_m", "support_torsional_stiffness_N_m_per_rad",
              "support_torsional_damping_N_m_s_per_rad"});
  driver::StepOffSpec s;
  s.time = n.number("time_s", Range::closed(0, 3600));
  s.secondFootDelay = n.numberOr("second_foot_after_s", s.secondFootDelay, Range::closed(0, 5));
  s.stepBack = n.numberOr("step_back_m", s.stepBack, Range::closed(0, 3));
  s.stepDuration = n.numberOr("step_duration_s", s.stepDuration, Range::closed(0.05, 10));
  s.stiffness = n.numberOr("support_stiffness_N_per_m", s.stiffness, Range::closed(100, 1e6));
  s.damping = n.numberOr("support_damping_N_s_per_m", s.damping, Range::closed(0, 1e5));
  s.torsionalStiffness =
      n.numberOr("support_torsional_stiffness_N_m_per_rad", s.torsionalStiffness, Range::closed(1, 1e5));
  s.torsionalDamping = n.numberOr("support_torsional_damping_N_m_s_per_rad", s.torsionalDamping, Range::closed(0, 1e4));
  if (s.time + s.secondFootDelay >= duration)
    n.errorAt("time_s", fmt::format("the second foot would leave at {:g} s (time_s + second_foot_after_s), not "
                                    "before the run ends at duration_s = {:g} s",
                                    s.time + s.secondFootDelay, duration));
  return s;
}

// ---- disturbances (model/disturbance_spec.h) ----

/// Largest force of a push or gust [N]: a hard shove of a person is a few hundred newtons.
const Range kDisturbanceForce = Range::closed(0.1, 1e4);
/// A point on a segment, a payload's position [m]: within the vehicle's and a person's size.
const Range kBodyOffset = Range::closed(-3, 3);

std::string lowerCase(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// The driver's 16 segments by Table III's name ("Torso", "L_Thigh", ...).
std::vector<SegmentRef> allSegments() {
  using anthropometry::SegmentKind;
  std::vector<SegmentRef> out;
  for (SegmentKind k : {SegmentKind::Pelvis, SegmentKind::Torso, SegmentKind::Neck, SegmentKind::Head})
    out.push_back({k, anthropometry::kMidline});
  for (SegmentKind k : {SegmentKind::UpperArm, SegmentKind::Forearm, SegmentKind::Hand, SegmentKind::Thigh,
                        SegmentKind::Calf, SegmentKind::Foot})
    for (Side side : kBothSides) out.push_back({k, side});
  return out;
}

/// The segment called `name` (Table III's spelling, any case), if there is one.
std::optional<SegmentRef> segmentCalled(const std::string& name) {
  for (const SegmentRef& s : allSegments())
    if (lowerCase(anthropometry::segmentName(s.kind, s.side)) == lowerCase(name)) return s;
  return std::nullopt;
}

std::string segmentChoices() {
  std::string out;
  for (const SegmentRef& s : allSegments()) out += (out.empty() ? "" : ", ") + anthropometry::segmentName(s.kind, s.side);
  return out;
}

/// `key` of `n` as a driver segment; only a segmented driver has segments to push.
SegmentRef readSegment(const Node& n, const std::string& key, DriverKind model, SegmentRef fallback) {
  if (!n.has(key)) return fallback;
  if (model == DriverKind::Rigid) {
    n.errorAt(key, "a rigid driver is one body welded to the chassis, without segments: use driver.model: segmented");
    return fallback;
  }
  const std::string name = n.text(key);
  const std::optional<SegmentRef> s = segmentCalled(name);
  if (!s) n.errorAt(key, fmt::format("expected a segment of the driver ({}), found '{}'", segmentChoices(), name));
  return s.value_or(fallback);
}

/// `direction`: forward/backward/left/right (horizontal, relative to the heading at the start) or a
/// vector in Ground, normalised.
void readDirection(const Node& n, ExternalForceSpec& f) {
  if (!n.has("direction")) return;
  const Node d = n.child("direction");
  if (d.isScalar()) {
    const std::optional<ForceDirection> dir = parseName<ForceDirection>(d.asText());
    if (!dir) d.error("expected forward, backward, left, right (relative to the vehicle's heading at the start) or a "
                      "vector [x, y, z] in Ground");
    f.direction = dir.value_or(f.direction);
    return;
  }
  const SimTK::Vec3 v = yaml::vec3(n, "direction", Range::closed(-1e3, 1e3));
  if (!v.isFinite()) return;
  if (v.norm() < 1e-9) {
    d.error("expected a direction: the vector [x, y, z] has no length");
    return;
  }
  const SimTK::Vec3 u = v / v.norm();
  f.direction = ForceDirection::Ground;
  f.groundDirection = {u[0], u[1], u[2]};
}

/// `point` (com or a landmark of the segment) or `point_m` (segment frame), not both.
void readPoint(const Node& n, ExternalForceSpec& f) {
  if (n.has("point") && n.has("point_m")) n.errorAt("point_m", "give one of point (com or a landmark) and point_m");
  if (n.has("point")) f.pointName = n.text("point");
  if (n.has("point_m")) {
    const SimTK::Vec3 p = yaml::vec3(n, "point_m", kBodyOffset);
    f.pointName.clear();
    f.point = {p[0], p[1], p[2]};
  }
}

/// What a push and a gust share: the force, its start, where it acts and how the response is judged.
void readForceCommon(const Node& n, ExternalForceSpec& f, DriverKind model, double duration) {
  f.pulse.magnitude = n.number("force_N", kDisturbanceForce);
  f.pulse.start = n.number("start_s", Range::closed(0, duration));
  if (f.pulse.start >= duration)
    n.errorAt("start_s", fmt::format("the {} must begin before the run ends at duration_s = {:g} s, found {:g}",
                                     nameOf(f.kind), duration, f.pulse.start));
  // A rigid driver has no segments: the force needs the segmented one even with the default segment.
  if (model == DriverKind::Rigid && !n.has("segment"))
    n.error(fmt::format("a {} acts on a segment of the driver; a rigid driver has none: use driver.model: segmented",
                        nameOf(f.kind)));
  f.segment = readSegment(n, "segment", model, f.segment);
  readPoint(n, f);
  readDirection(n, f);
  f.settleSpeed = n.numberOr("settle_speed_m_per_s", f.settleSpeed, Range::closed(0.001, 1));
  f.settlePitch = n.numberOr("settle_pitch_deg", f.settlePitch, Range::closed(0.01, 10), units::kDegree);
  f.settleHold = n.numberOr("settle_hold_s", f.settleHold, Range::closed(0, 60));
}

const std::vector<std::string> kForceKeys{"force_N", "start_s", "segment", "point", "point_m", "direction",
                                          "settle_speed_m_per_s", "settle_pitch_deg", "settle_hold_s"};

std::vector<std::string> withForceKeys(std::vector<std::string> own) {
  own.insert(own.end(), kForceKeys.begin(), kForceKeys.end());
  return own;
}

/// A push: `force_N` for `duration_s` (its width at half force) with raised-cosine edges of `edge_s`,
/// so its impulse is force_N·duration_s (model/force_pulse.h).
ExternalForceSpec readPush(const Node& n, const std::string& key, DriverKind model, double duration) {
  n.onlyKeys(withForceKeys({"duration_s", "edge_s"}));
  ExternalForceSpec f;
  f.key = key;
  f.kind = ExternalForceKind::Push;
  readForceCommon(n, f, model, duration);
  const double width = n.number("duration_s", Range::closed(0.002, 60));
  const double edge = n.numberOr("edge_s", f.pulse.rise, Range::closed(0.001, 10));
  if (std::isfinite(width) && edge > width)
    n.errorAt("edge_s", fmt::format("the edges must fit in the push: expected at most duration_s ({:g} s), found {:g}",
                                    width, edge));
  f.pulse.rise = f.pulse.fall = edge;
  f.pulse.hold = std::max(0.0, width - edge);
  return f;
}

/// A gust: `force_N` reached over `rise_s`, held for `hold_s`, gone over `fall_s` (a wind force,
/// ½·rho·v²·C_d·A: README, "Disturbances").
ExternalForceSpec readGust(const Node& n, const std::string& key, DriverKind model, double duration) {
  n.onlyKeys(withForceKeys({"rise_s", "hold_s", "fall_s"}));
  ExternalForceSpec f;
  f.key = key;
  f.kind = ExternalForceKind::Gust;
  readForceCommon(n, f, model, duration);
  f.pulse.rise = n.number("rise_s", Range::closed(0.001, 3600));
  f.pulse.hold = n.number("hold_s", Range::closed(0, 3600));
  f.pulse.fall = n.number("fall_s", Range::closed(0.001, 3600));
  return f;
}

/// A payload: `mass_kg` at `position_m` on the chassis, the handlebar (from the grips' midpoint) or a
/// segment of the driver (a backpack: Torso).
PayloadSpec readPayload(const Node& n, const std::string& key, DriverKind model) {
  n.onlyKeys({"mass_kg", "attached_to", "position_m"});
  PayloadSpec p;
  p.key = key;
  p.mass = n.number("mass_kg", Range::closed(0.01, 200));
  const std::string to = n.text("attached_to");
  if (const std::optional<PayloadMount> mount = parseName<PayloadMount>(lowerCase(to))) {
    p.mount = *mount;
  } else if (n.has("attached_to") && n.child("attached_to").isScalar()) {
    p.mount = PayloadMount::Segment;
    if (segmentCalled(to))
      p.segment = readSegment(n, "attached_to", model, p.segment);
    else
      n.errorAt("attached_to", fmt::format("expected chassis, handlebar or a segment of the driver ({}), found '{}'",
                                           segmentChoices(), to));
  }
  if (n.has("position_m")) {
    const SimTK::Vec3 at = yaml::vec3(n, "position_m", kBodyOffset);
    p.position = {at[0], at[1], at[2]};
  }
  return p;
}

/// `disturbances`: a list, each item a map with one key, push, gust or payload.
DisturbanceSpec readDisturbances(const Node& root, DriverKind model, double duration) {
  DisturbanceSpec d;
  if (!root.has("disturbances")) return d;
  const Node list = root.child("disturbances");
  if (!list.isSequence()) {
    list.error("expected a list of disturbances, each one of push, gust or payload");
    return d;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Node item = list.element(i);
    if (!item.isMap() || item.size() != 1) {
      item.error("expected one disturbance written as a map with one key: push, gust or payload");
      continue;
    }
    item.onlyKeys({"push", "gust", "payload"});
    const std::string type = item.keys().front();
    const std::string key = fmt::format("disturbances[{}].{}", i, type);
    if (type == "push") d.forces.push_back(readPush(item.child(type), key, model, duration));
    else if (type == "gust") d.forces.push_back(readGust(item.child(type), key, model, duration));
    else if (type == "payload") d.payloads.push_back(readPayload(item.child(type), key, model));
  }
  return d;
}

VehicleChoice readVehicle(const Node& n, const std::string& file) {
  n.onlyKeys({"file", "tire_set"});
  VehicleChoice v;
  v.file = resolveBeside(file, n.text("file"));
  v.tireSet = n.textOr("tire_set", "");
  n.checkFileAt("file", v.file);
  return v;
}

DriverLeanSetpoint readLean(const Node& n) {
  n.onlyKeys({"gain_m_per_s2_per_deg", "dead_band_deg", "max_speed_m_per_s", "max_reverse_speed_m_per_s",
              "max_acceleration_m_per_s2"});
  DriverLeanSetpoint p;
  p.gain = n.number("gain_m_per_s2_per_deg", Range::closed(-100, 100), 1.0 / units::kDegree);
  p.deadBand = n.number("dead_band_deg", Range::closed(0, 30), units::kDegree);
  p.maxSpeed = n.number("max_speed_m_per_s", Range::closed(0, 10));
  p.maxReverseSpeed = n.numberOr("max_reverse_speed_m_per_s", p.maxReverseSpeed, Range::closed(0, 10));
  p.maxAcceleration = n.number("max_acceleration_m_per_s2", Range::closed(0.01, 20));
  return p;
}

SetpointSpec readSetpoint(const Node& n) {
  n.onlyKeys({"initial_speed_m_per_s", "speed", "driver_lean", "yaw_rate"});
  SetpointSpec s;
  s.initialSpeed = n.numberOr("initial_speed_m_per_s", s.initialSpeed, Range::closed(-10, 10));
  if (n.has("speed") == n.has("driver_lean"))
    n.error("give exactly one of 'speed' (an external profile) and 'driver_lean' (set by the driver)");
  if (n.has("speed")) s.speed = readProfile(n.child("speed"), kSpeedUnits, s.initialSpeed);
  else s.speed = ReferenceProfile(s.initialSpeed);
  if (n.has("driver_lean")) {
    s.driverAssigned = true;
    s.lean = readLean(n.child("driver_lean"));
  }
  s.yawRate = n.has("yaw_rate") ? readProfile(n.child("yaw_rate"), kYawUnits, 0.0) : ReferenceProfile(0.0);
  return s;
}

SensorNoiseSpec readSensors(const Node& n) {
  n.onlyKeys({"encoder_counts_per_rev", "imu_pitch_noise_deg", "imu_rate_noise_deg_per_s",
              "imu_pitch_bias_deg", "seed"});
  SensorNoiseSpec s;
  if (n.has("encoder_counts_per_rev"))
    s.encoderCountsPerRev = static_cast<int>(n.integer("encoder_counts_per_rev", Range::closed(0, 1e7)));
  s.pitchNoise = n.numberOr("imu_pitch_noise_deg", s.pitchNoise, Range::closed(0, 10), units::kDegree);
  s.rateNoise = n.numberOr("imu_rate_noise_deg_per_s", s.rateNoise, Range::closed(0, 100), units::kDegree);
  s.pitchBias = n.numberOr("imu_pitch_bias_deg", s.pitchBias, Range::closed(-10, 10), units::kDegree);
  if (n.has("seed")) s.seed = static_cast<unsigned>(n.integer("seed", Range::closed(0, 4294967295.0)));
  return s;
}

ControllerSpec readController(const Node& n) {
  n.onlyKeys({"rate_Hz", "gains", "poles", "include_rotor_inertia", "yaw_gain_Nm_per_rad_per_s", "sensors"});
  ControllerSpec c;
  c.rate = n.numberOr("rate_Hz", c.rate, Range::closed(50, 20000));
  if (n.has("gains")) {
    const Node g = n.child("gains");
    if (g.isScalar() && g.asText() == "design") {
      // designed at start-up
    } else {
      const std::vector<double> values = n.numbers("gains", Range::closed(-1e6, 1e6));
      if (values.size() != 4)
        n.errorAt("gains", fmt::format("expected 'design' or a list of 4 gains [N·m/rad, N·m/rad, N·m·s/rad, "
                                       "N·m·s/rad], found {} values", values.size()));
      else
        c.gains = std::array<double, 4>{values[0], values[1], values[2], values[3]};
    }
  }
  if (n.has("poles")) {
    try {
      c.poles = parsePoles(n.text("poles"), "controller.poles");
      validatePoles(c.poles, "controller.poles");
    } catch (const InputError& e) {
      n.errorAt("poles", e.diagnostics().front().message);
    }
  }
  c.includeRotorInertia = n.booleanOr("include_rotor_inertia", c.includeRotorInertia);
  c.yawGain = n.numberOr("yaw_gain_Nm_per_rad_per_s", c.yawGain, Range::closed(0, 1e4));
  if (n.has("sensors")) c.sensors = readSensors(n.child("sensors"));
  return c;
}

std::string commaList(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

PitchShutdownSpec readPitchShutdown(const Node& n) {
  n.onlyKeys({"enabled", "backward_deg", "forward_deg"});
  PitchShutdownSpec s;
  s.enabled = n.booleanOr("enabled", s.enabled);
  s.backward = n.numberOr("backward_deg", s.backward, Range::closed(1, 60), units::kDegree);
  s.forward = n.numberOr("forward_deg", s.forward, Range::closed(1, 60), units::kDegree);
  return s;
}

RiderDetectionSpec readRiderDetection(const Node& n) {
  n.onlyKeys({"enabled", "foot_threshold_N", "warning_time_s", "absent_time_s"});
  RiderDetectionSpec s;
  s.enabled = n.booleanOr("enabled", s.enabled);
  s.footThreshold = n.numberOr("foot_threshold_N", s.footThreshold, Range::closed(1, 500));
  s.warningTime = n.numberOr("warning_time_s", s.warningTime, Range::closed(0, 5));
  s.absentTime = n.numberOr("absent_time_s", s.absentTime, Range::closed(0, 5));
  return s;
}

TorqueHeadroomSpec readTorqueHeadroom(const Node& n) {
  n.onlyKeys({"enabled", "warning_percent_peak", "reduction_percent_peak", "hold_s", "speed_reduction_m_per_s"});
  TorqueHeadroomSpec s;
  s.enabled = n.booleanOr("enabled", s.enabled);
  s.warningShare = n.numberOr("warning_percent_peak", s.warningShare, Range::closed(10, 100), 0.01);
  s.reductionShare = n.numberOr("reduction_percent_peak", s.reductionShare, Range::closed(10, 100), 0.01);
  s.holdTime = n.numberOr("hold_s", s.holdTime, Range::closed(0.001, 5));
  s.speedReduction = n.numberOr("speed_reduction_m_per_s", s.speedReduction, Range::closed(0.01, 5));
  return s;
}

TiltBackSpec readTiltBack(const Node& n) {
  n.onlyKeys({"enabled", "speed_limit_m_per_s", "gain_deg_per_m_per_s", "integral_time_s", "onset_below_limit_m_per_s",
              "max_tilt_deg", "rate_deg_per_s"});
  TiltBackSpec s;
  s.enabled = n.booleanOr("enabled", s.enabled);
  s.speedLimit = n.numberOr("speed_limit_m_per_s", s.speedLimit, Range::closed(0.1, 10));
  s.gain = n.numberOr("gain_deg_per_m_per_s", s.gain, Range::closed(0.1, 200), units::kDegree);
  s.integralTime = n.numberOr("integral_time_s", s.integralTime, Range::closed(0.1, 1e9));
  s.onsetMargin = n.numberOr("onset_below_limit_m_per_s", s.onsetMargin, Range::closed(0, 5));
  if (s.onsetMargin >= s.speedLimit)
    n.errorAt("onset_below_limit_m_per_s", fmt::format("the tilt must begin above standstill: expected less than the "
                                                       "speed limit ({:g} m/s), found {:g}", s.speedLimit, s.onsetMargin));
  s.maxTilt = n.numberOr("max_tilt_deg", s.maxTilt, Range::closed(0.1, 15), units::kDegree);
  s.rate = n.numberOr("rate_deg_per_s", s.rate, Range::closed(0.1, 100), units::kDegree);
  return s;
}

VehicleFaultSpec readFault(const Node& n, double duration) {
  VehicleFaultSpec s;
  n.onlyKeys({"time_s", "action", "stop_within_s", "hold_at_rest_s", "rest_margin_s"});
  s.enabled = true;
  s.time = n.number("time_s", Range::closed(0, duration));
  s.action = n.choiceOr("action", s.action);
  s.stopWithin = n.numberOr("stop_within_s", s.stopWithin, Range::closed(0.1, 600));
  s.holdAtRest = n.numberOr("hold_at_rest_s", s.holdAtRest, Range::closed(0, 600));
  s.restMargin = n.numberOr("rest_margin_s", s.restMargin, Range::closed(0, 60));
  if (s.restMargin >= s.stopWithin)
    n.errorAt("rest_margin_s", fmt::format("expected less than stop_within_s ({:g} s), found {:g}", s.stopWithin,
                                           s.restMargin));
  if (s.action == SafetyAction::TiltBack || s.action == SafetyAction::SpeedCap)
    n.errorAt("action", fmt::format("a fault stops the vehicle: expected brake_to_stop, controlled_shutdown or "
                                    "shutdown, found '{}'", nameOf(s.action)));
  return s;
}

SafetySpec readSafety(const Node& n, double duration) {
  n.onlyKeys({"enabled", "detectors", "force_rise_threshold_N", "force_rise_threshold_percent_standing",
              "force_rate_threshold_N_per_s", "force_rate_window_s", "force_rate_debounce_s", "pitch_limit_deg",
              "braking_deceleration_m_per_s2", "max_braking_pitch_deg", "stop_speed_m_per_s",
              "braking_release_s", "hold_check_s", "hold_tolerance_m", "pitch_shutdown",
              "torque_headroom", "rider_detection", "tilt_back", "fault"});
  SafetySpec s;
  s.enabled = n.booleanOr("enabled", s.enabled);
  if (n.has("detectors")) {
    const Node list = n.child("detectors");
    if (!list.isSequence()) {
      list.error("expected a list of detectors, e.g. [absolute, rate]");
    } else {
      s.detectors.clear();
      for (std::size_t i = 0; i < list.size(); ++i) {
        const Node e = list.element(i);
        const std::optional<PanicDetectorKind> kind = e.isScalar() ? parseName<PanicDetectorKind>(e.asText())
                                                                   : std::nullopt;
        if (!kind)
          e.error("expected one of " + commaList(namesOf<PanicDetectorKind>()));
        else if (std::find(s.detectors.begin(), s.detectors.end(), *kind) != s.detectors.end())
          e.error(fmt::format("detector '{}' is listed twice", e.asText()));
        else
          s.detectors.push_back(*kind);
      }
    }
  }
  // The crouch of scenario D raises the platform force by 0.26-0.50 of body weight, 30-250 N (README).
  s.forceRiseThreshold = n.numberOr("force_rise_threshold_N", s.forceRiseThreshold, Range::closed(1, 1e4));
  s.relativeRiseThreshold =
      n.numberOr("force_rise_threshold_percent_standing", s.relativeRiseThreshold, Range::closed(1, 200), 0.01);
  s.forceRateThreshold = n.numberOr("force_rate_threshold_N_per_s", s.forceRateThreshold, Range::closed(10, 1e5));
  s.forceRateWindow = n.numberOr("force_rate_window_s", s.forceRateWindow, Range::closed(0.001, 0.5));
  s.forceRateDebounce = n.numberOr("force_rate_debounce_s", s.forceRateDebounce, Range::closed(0, 0.5));
  s.pitchLimit = n.numberOr("pitch_limit_deg", s.pitchLimit, Range::closed(0.5, 60), units::kDegree);
  s.brakingDeceleration = n.numberOr("braking_deceleration_m_per_s2", s.brakingDeceleration, Range::closed(0.01, 10));
  s.maxBrakingPitch = n.numberOr("max_braking_pitch_deg", s.maxBrakingPitch, Range::closed(0.5, 60), units::kDegree);
  s.stopSpeed = n.numberOr("stop_speed_m_per_s", s.stopSpeed, Range::closed(0.001, 0.5));
  s.brakingRelease = n.numberOr("braking_release_s", s.brakingRelease, Range::closed(0, 10));
  s.holdCheckTime = n.numberOr("hold_check_s", s.holdCheckTime, Range::closed(0.1, 60));
  s.holdTolerance = n.numberOr("hold_tolerance_m", s.holdTolerance, Range::closed(0.001, 1));
  s.pitchShutdown = readPitchShutdown(n.section("pitch_shutdown"));
  s.torqueHeadroom = readTorqueHeadroom(n.section("torque_headroom"));
  s.riderDetection = readRiderDetection(n.section("rider_detection"));
  s.tiltBack = readTiltBack(n.section("tilt_back"));
  if (n.has("fault")) s.fault = readFault(n.child("fault"), duration);
  return s;
}

SimulationSpec readSimulation(const Node& n, double duration) {
  n.onlyKeys({"integrator", "step_s", "accuracy", "fall_pitch_deg", "gear_constraint"});
  SimulationSpec s;
  s.duration = duration;
  s.integrator = n.choiceOr("integrator", s.integrator);
  const bool automatic = !n.has("step_s") || (n.child("step_s").isScalar() && n.child("step_s").asText() == "auto");
  if (!automatic) s.step = n.number("step_s", Range::closed(1e-5, 0.01));
  s.gear = n.choiceOr("gear_constraint", s.gear);
  s.accuracy = n.numberOr("accuracy", s.accuracy, Range::closed(1e-10, 0.1));
  s.fallPitch = n.numberOr("fall_pitch_deg", s.fallPitch, Range::closed(5, 89), units::kDegree);
  return s;
}

/// A snapshot view must be one the renderer knows: checked with the file, not after the run.
void checkView(const Node& view) {
  try {
    render::cameraForView(view.asText(), SimTK::Vec3(0));
  } catch (const InputError& e) {
    view.error(e.diagnostics().front().message);
  }
}

/// The pictures asked for must be few enough to draw and must not share a file name (the time to 0.01 s):
/// one would overwrite the other.
void checkSnapshotCount(const Node& s, const SnapshotSpec& spec, double duration) {
  const double periodic = spec.every > 0 && std::isfinite(spec.every) ? std::floor(duration / spec.every + 1e-9) + 1 : 0;
  const double pictures = (static_cast<double>(spec.times.size()) + periodic) * static_cast<double>(spec.views.size());
  if (pictures > kMaxSnapshots) {
    s.errorAt(periodic > 0 ? "every_s" : "times_s",
              fmt::format("{:g} pictures asked for ({} views); at most {:g} are drawn", pictures, spec.views.size(),
                          kMaxSnapshots));
    return;
  }
  std::map<std::string, double> names;  // the time part of the file name -> the first time given
  std::vector<double> all = spec.times;
  for (int k = 0; k < periodic; ++k) all.push_back(k * spec.every);
  for (double t : all) {
    const std::string name = fmt::format("{:.2f}", t);
    const auto [at, inserted] = names.emplace(name, t);
    if (!inserted && std::abs(at->second - t) > 1e-9)
      s.errorAt("times_s", fmt::format("snapshots at {:g} s and {:g} s would both be written as '<view>-t{}.png' (the "
                                       "name holds the time to 0.01 s): one would overwrite the other",
                                       at->second, t, name));
  }
}

/// A film frame size [px]: even, because yuv420p (the H.264 pixel format browsers play) stores colour
/// for 2x2 pixel blocks.
int evenPixels(const Node& v, const std::string& key, int fallback, double largest) {
  if (!v.has(key)) return fallback;
  const long long pixels = v.integer(key, Range::closed(16, largest));
  if (pixels % 2 != 0)
    v.errorAt(key, fmt::format("expected an even number of pixels (H.264 in yuv420p, which browsers play, stores "
                               "colour per 2x2 block), found {}", pixels));
  return static_cast<int>(pixels);
}

/// outputs.video: drawn from the recorded configurations, so no more frames per second than samples.
VideoSpec readVideo(const Node& v, double rate, double duration) {
  v.onlyKeys({"fps", "view", "width_px", "height_px"});
  VideoSpec video;
  video.fps = static_cast<int>(v.integer("fps", Range::closed(1, kMaxVideoFps)));
  if (video.fps > rate)
    v.errorAt("fps", fmt::format("{} frames per second is more than outputs.rate_Hz = {:g} recorded samples per "
                                 "second: frames would repeat samples (raise rate_Hz or lower fps)",
                                 video.fps, rate));
  const double frames = std::floor(duration * video.fps + 1e-9) + 1;
  if (video.fps > 0 && frames > kMaxVideoFrames)
    v.errorAt("fps", fmt::format("{} frames per second over the {:g} s run makes {:g} frames; at most {:g} are drawn "
                                 "(a lower fps, or a shorter run)",
                                 video.fps, duration, frames, kMaxVideoFrames));
  video.view = v.textOr("view", video.view);
  if (v.has("view") && v.child("view").isScalar()) checkView(v.child("view"));
  video.width = evenPixels(v, "width_px", video.width, kMaxVideoWidth);
  video.height = evenPixels(v, "height_px", video.height, kMaxVideoHeight);
  return video;
}

OutputSpec readOutputs(const Node& n, double duration) {
  n.onlyKeys({"rate_Hz", "plots", "snapshots", "frames", "video"});
  OutputSpec o;
  o.rate = n.numberOr("rate_Hz", o.rate, Range::closed(1, 10000));
  if (std::isfinite(o.rate) && duration * o.rate > kMaxSamples)
    n.errorAt("rate_Hz", fmt::format("{:g} Hz over the {:g} s run records {:g} samples; at most {:g} (states.csv "
                                     "must stay readable by ridersim render)",
                                     o.rate, duration, duration * o.rate, kMaxSamples));
  o.plots = n.booleanOr("plots", o.plots);
  if (n.has("snapshots")) {
    const Node s = n.child("snapshots");
    s.onlyKeys({"times_s", "every_s", "views", "width_px", "height_px"});
    if (s.has("times_s")) {
      for (double t : s.numbers("times_s", kTableTime)) {
        if (t <= duration) o.snapshots.times.push_back(t);
        else s.warningAt("times_s", fmt::format("snapshot at {:g} s is after the end of the run ({:g} s): skipped", t, duration));
      }
    }
    // 0 = no periodic snapshots; otherwise at least a millisecond, and at most kMaxSnapshots pictures.
    o.snapshots.every = s.numberOr("every_s", o.snapshots.every, Range::closed(0, 3600));
    // File names carry the time to 0.01 s: a shorter interval would name two pictures alike.
    if (o.snapshots.every > 0 && o.snapshots.every < 0.01) {
      s.errorAt("every_s", fmt::format("expected 0 (none) or a number in [0.01, 3600], found {:g}", o.snapshots.every));
      o.snapshots.every = 0;  // reported: no count from it
    }
    if (s.has("views")) {
      const Node views = s.child("views");
      o.snapshots.views.clear();
      for (std::size_t i = 0; i < views.size(); ++i) {
        const Node view = views.element(i);
        o.snapshots.views.push_back(view.asText());
        if (view.isScalar()) checkView(view);
      }
      if (!views.isSequence() || o.snapshots.views.empty())
        views.error("expected a list of view names, e.g. [side, three-quarter]");
    }
    checkSnapshotCount(s, o.snapshots, duration);
    if (s.has("width_px")) o.snapshots.width = static_cast<int>(s.integer("width_px", Range::closed(16, 7680)));
    if (s.has("height_px")) o.snapshots.height = static_cast<int>(s.integer("height_px", Range::closed(16, 4320)));
  }
  if (n.has("frames")) {
    const Node f = n.child("frames");
    f.onlyKeys({"every_ms", "view", "width_px", "height_px"});
    // Frames come from the recorded configurations: no closer than the recording rate.
    o.frames.every = f.number("every_ms", Range::closed(1000.0 / o.rate, 60000), units::kMillisecond);
    o.frames.view = f.textOr("view", o.frames.view);
    if (f.has("view") && f.child("view").isScalar()) checkView(f.child("view"));
    const double frames = std::floor(duration / o.frames.every) + 1;
    if (std::isfinite(o.frames.every) && frames > kMaxFrames)
      f.errorAt("every_ms", fmt::format("{:g} ms over the {:g} s run makes {:g} frames; at most {:g} are drawn (a "
                                        "longer interval, or a shorter run)",
                                        o.frames.every / units::kMillisecond, duration, frames, kMaxFrames));
    if (f.has("width_px")) o.frames.width = static_cast<int>(f.integer("width_px", Range::closed(16, 3840)));
    if (f.has("height_px")) o.frames.height = static_cast<int>(f.integer("height_px", Range::closed(16, 2160)));
  }
  if (n.has("video")) o.video = readVideo(n.child("video"), o.rate, duration);
  return o;
}

LoadedScenario readScenario(yaml::Document& doc, const std::vector<ScenarioOverride>& overrides) {
  for (const ScenarioOverride& o : overrides) doc.set(o.key, o.value);
  const Node root = doc.root();
  root.onlyKeys({"name", "description", "duration_s", "subject", "driver", "vehicle", "ground", "setpoint",
                 "controller", "safety", "simulation", "outputs", "disturbances"});
  LoadedScenario out;
  Scenario& s = out.scenario;
  s.sourceFile = doc.file();
  s.overrides = overrides;
  s.name = root.textOr("name", fs::path(doc.file()).stem().string());
  if (const std::string problem = folderNameProblem(s.name); !problem.empty())
    root.errorAt("name", "the scenario's name " + problem + ": it names the default output folder out/<name>, so it "
                         "must be a plain folder name (no '/', not starting with '.' or '-', at most 100 bytes)");
  s.description = root.textOr("description", "");
  const double duration = root.number("duration_s", Range::closed(0.001, 3600));
  // A bad duration is reported once; later checks against it use the largest allowed one.
  const double durationBound = std::isfinite(duration) ? duration : 3600.0;
  const std::string& file = doc.file();
  s.subject = readSubject(root.child("subject"));
  s.driver = readDriver(root.child("driver"), file);
  s.driver.stepOff = readStepOff(root.child("driver"), s.driver.model, durationBound);
  s.vehicle = readVehicle(root.child("vehicle"), file);
  if (root.has("ground")) {
    s.groundFile = resolveBeside(file, root.text("ground"));
    root.checkFileAt("ground", s.groundFile);
    s.places["ground"] = root.placeOf("ground");
  }
  s.setpoint = readSetpoint(root.child("setpoint"));
  s.controller = readController(root.section("controller"));
  s.safety = readSafety(root.section("safety"), durationBound);
  if (s.safety.enabled && s.safety.tiltBack.enabled && !s.setpoint.driverAssigned)
    root.section("safety").section("tilt_back").errorAt(
        "enabled", "tilt-back slows a rider through the lean set-point (setpoint.driver_lean); with an external "
                   "speed profile use the profile's own limit");
  s.simulation = readSimulation(root.section("simulation"), duration);
  s.outputs = readOutputs(root.section("outputs"), durationBound);
  s.disturbances = readDisturbances(root, s.driver.model, durationBound);
  for (const auto& [section, key] : {std::pair<const char*, const char*>{"subject", "height_m"},
                                     {"vehicle", "file"}, {"driver", "posture"}, {"controller", "poles"}})
    if (root.section(section).has(key)) s.places[std::string(section) + "." + key] = root.section(section).placeOf(key);
  out.warnings = doc.finish();
  return out;
}

}  // namespace

ScenarioOverride parseOverride(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set", fmt::format("expected key=value (e.g. safety.force_rise_threshold_N=200), "
                                          "found '{}'", utf8::printable(text)));
  return {text.substr(0, eq), text.substr(eq + 1)};
}

LoadedScenario loadScenario(const std::string& file, const std::vector<ScenarioOverride>& overrides) {
  yaml::Document doc = yaml::Document::load(file);
  return readScenario(doc, overrides);
}

LoadedScenario parseScenario(const std::string& text, const std::string& name,
                             const std::vector<ScenarioOverride>& overrides) {
  yaml::Document doc = yaml::Document::parse(text, name);
  return readScenario(doc, overrides);
}

}  // namespace ridersim

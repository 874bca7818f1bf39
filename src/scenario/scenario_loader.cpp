#include "scenario/scenario_loader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "anthropometry/scaling.h"
#include "core/field_one_of.h"
#include "core/field_yaml.h"
#include "scenario/disturbance_items.h"
#include "core/paths.h"
#include "core/units.h"
#include "core/utf8.h"
#include "core/yaml_reader.h"
#include "motion/opensim_table.h"
#include "render/camera.h"

namespace ridersim::scenario {

namespace {

namespace fs = std::filesystem;
using yaml::Node;
using yaml::Range;

/// Table times are at least a millisecond apart [s].
constexpr double kMinTableStep = 1e-3;
/// Most pictures a run draws (snapshot times and every_s, times the views): each takes about a second.
constexpr double kMaxSnapshots = 1000;
/// Most frames of a frame sequence.
constexpr double kMaxFrames = 20000;
/// Most frames of a film: an hour at 25 frames per second. Each frame is drawn and encoded (0.1-0.2 s
/// at 640x360 on two busy cores), so such a film takes hours, but only the MP4 grows on disk.
constexpr double kMaxVideoFrames = 90000;

/// Most recorded samples (duration × outputs.rate_Hz): states.csv stays below the 2 GiB that
/// `ridersim render` reads back (core/input_file.h): an hour at the default 200 Hz is 720 000.
constexpr double kMaxSamples = 1e6;

// ---- reference profiles (scenario/profile_segments.h) ----

template <ProfileQuantity Q>
void addSegment(const Node&, const HoldSegment<Q>& h, control::ReferenceProfile& profile) {
  if (std::isfinite(h.duration)) profile.hold(h.duration);
}

template <ProfileQuantity Q>
void addSegment(const Node& p, const RampSegment<Q>& r, control::ReferenceProfile& profile) {
  if (r.rate.has_value() == r.duration.has_value()) {
    p.error(fmt::format("give exactly one of 'rate_{}' and 'duration_s'", profileUnits(Q).rate));
    return;
  }
  if (r.rate) {
    if (std::isfinite(r.target + *r.rate)) profile.rampAtRate(r.target, *r.rate);
  } else if (std::isfinite(r.target + *r.duration)) {
    profile.rampOver(r.target, *r.duration);
  }
}

template <ProfileQuantity Q>
void addSegment(const Node&, const StepSegment<Q>& s, control::ReferenceProfile& profile) {
  if (std::isfinite(s.target)) profile.step(s.target);
}

/// A table's times start at 0 and increase by at least kMinTableStep, one value each.
template <ProfileQuantity Q>
void addSegment(const Node& p, const TableSegment<Q>& table, control::ReferenceProfile& profile) {
  const std::vector<double>&t = table.times, &v = table.values;
  if (t.size() != v.size() || t.size() < 2) {
    p.error(fmt::format("time_s and {} need the same number (>= 2) of entries", profileUnits(Q).table));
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

template <ProfileQuantity Q>
control::ReferenceProfile readProfile(const Node& list, double initial) {
  control::ReferenceProfile profile(initial);
  fields::readOneOfList<HoldSegment<Q>, RampSegment<Q>, StepSegment<Q>, TableSegment<Q>>(
      list, {"segment", "expected a list of segments (hold, ramp, step, table)"},
      [&](std::size_t, const Node& section, const auto& segment) { addSegment<Q>(section, segment, profile); });
  return profile;
}

// ---- disturbances (model/disturbance_spec.h) ----

std::string lowerCase(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// The driver's 16 segments by Table III's name ("Torso", "L_Thigh", ...).
std::vector<model::SegmentRef> allSegments() {
  using anthropometry::SegmentKind;
  std::vector<model::SegmentRef> out;
  for (SegmentKind k : {SegmentKind::Pelvis, SegmentKind::Torso, SegmentKind::Neck, SegmentKind::Head})
    out.push_back({k, anthropometry::kMidline});
  for (SegmentKind k : {SegmentKind::UpperArm, SegmentKind::Forearm, SegmentKind::Hand, SegmentKind::Thigh,
                        SegmentKind::Calf, SegmentKind::Foot})
    for (Side side : kBothSides) out.push_back({k, side});
  return out;
}

/// The segment called `name` (Table III's spelling, any case), if there is one.
std::optional<model::SegmentRef> segmentCalled(const std::string& name) {
  for (const model::SegmentRef& s : allSegments())
    if (lowerCase(anthropometry::segmentName(s.kind, s.side)) == lowerCase(name)) return s;
  return std::nullopt;
}

std::string segmentChoices() {
  std::string out;
  for (const model::SegmentRef& s : allSegments()) out += (out.empty() ? "" : ", ") + anthropometry::segmentName(s.kind, s.side);
  return out;
}

/// The segment `name` given as `key` of `n`; only a segmented driver has segments to push.
model::SegmentRef segmentOf(const Node& n, const std::string& key, const std::string& name, model::DriverKind model,
                     model::SegmentRef fallback) {
  if (model == model::DriverKind::Rigid) {
    n.errorAt(key, "a rigid driver is one body welded to the chassis, without segments: use driver.model: segmented");
    return fallback;
  }
  const std::optional<model::SegmentRef> s = segmentCalled(name);
  if (!s) n.errorAt(key, fmt::format("expected a segment of the driver ({}), found '{}'", segmentChoices(), name));
  return s.value_or(fallback);
}

/// What a push and a gust share, read by ForceKeys (scenario/disturbance_items.h): checked against the
/// run's duration and the driver model, the segment found, one way of giving the point.
void checkForce(const Node& n, model::ExternalForceSpec& f, const std::string& segment, model::DriverKind model, double duration) {
  if (f.pulse.start >= duration)
    n.errorAt("start_s", fmt::format("the {} must begin before the run ends at duration_s = {:g} s, found {:g}",
                                     nameOf(f.kind), duration, f.pulse.start));
  // A rigid driver has no segments: the force needs the segmented one even with the default segment.
  if (model == model::DriverKind::Rigid && !n.has("segment"))
    n.error(fmt::format("a {} acts on a segment of the driver; a rigid driver has none: use driver.model: segmented",
                        nameOf(f.kind)));
  if (n.has("segment")) f.segment = segmentOf(n, "segment", segment, model, f.segment);
  if (n.has("point") && n.has("point_m")) n.errorAt("point_m", "give one of point (com or a landmark) and point_m");
  if (n.has("point_m")) f.pointName.clear();
}

/// A push's edges fit in it: its hold is what the edges leave of its width.
model::ExternalForceSpec pushOf(const Node& n, PushItem push, model::DriverKind model, double duration) {
  model::ExternalForceSpec& f = push.force;
  checkForce(n, f, push.segment, model, duration);
  const double edge = f.pulse.rise;
  if (std::isfinite(push.width) && edge > push.width)
    n.errorAt("edge_s", fmt::format("the edges must fit in the push: expected at most duration_s ({:g} s), found {:g}",
                                    push.width, edge));
  f.pulse.fall = edge;
  f.pulse.hold = std::max(0.0, push.width - edge);
  return f;
}

/// A payload's mount: chassis, handlebar or a segment of the driver.
model::PayloadSpec payloadOf(const Node& n, PayloadItem item, model::DriverKind model) {
  model::PayloadSpec& p = item.payload;
  const std::string& to = item.attachedTo;
  if (const std::optional<model::PayloadMount> mount = parseName<model::PayloadMount>(lowerCase(to))) {
    p.mount = *mount;
  } else if (n.has("attached_to") && n.child("attached_to").isScalar()) {
    p.mount = model::PayloadMount::Segment;
    if (segmentCalled(to))
      p.segment = segmentOf(n, "attached_to", to, model, p.segment);
    else
      n.errorAt("attached_to", fmt::format("expected chassis, handlebar or a segment of the driver ({}), found '{}'",
                                           segmentChoices(), to));
  }
  return p;
}

/// `disturbances`: a list, each item a map with one key, push, gust or payload.
model::DisturbanceSpec readDisturbances(const Node& root, model::DriverKind model, double duration) {
  model::DisturbanceSpec d;
  if (!root.has("disturbances")) return d;
  struct Add {
    model::DisturbanceSpec& d;
    model::DriverKind model;
    double duration;
    static std::string keyOf(std::size_t i, std::string_view kind) { return fmt::format("disturbances[{}].{}", i, kind); }
    void operator()(std::size_t i, const Node& n, const PushItem& push) const {
      d.forces.push_back(pushOf(n, push, model, duration));
      d.forces.back().key = keyOf(i, PushItem::kKey);
    }
    void operator()(std::size_t i, const Node& n, GustItem gust) const {
      checkForce(n, gust.force, gust.segment, model, duration);
      d.forces.push_back(gust.force);
      d.forces.back().key = keyOf(i, GustItem::kKey);
    }
    void operator()(std::size_t i, const Node& n, const PayloadItem& payload) const {
      d.payloads.push_back(payloadOf(n, payload, model));
      d.payloads.back().key = keyOf(i, PayloadItem::kKey);
    }
  };
  // A push or gust starts within the run: its items are read with that range.
  PushItem push;
  GustItem gust;
  push.latestStart = gust.latestStart = duration;
  fields::readOneOfList(root.child("disturbances"),
                        {"disturbance", "expected a list of disturbances, each one of push, gust or payload"},
                        Add{d, model, duration}, std::tuple{push, gust, PayloadItem{}});
  return d;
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

}  // namespace

// ---- the custom values (setting_views.h) ----

namespace {

/// The name of a scenario, given or the file's (then `key` is absent and `n` the file's root).
void checkFolderName(const Node& n, const std::string& key, const std::string& name) {
  if (const std::string problem = folderNameProblem(name); !problem.empty())
    n.errorAt(key, "the scenario's name " + problem + ": it names the default output folder out/<name>, so it "
                   "must be a plain folder name (no '/', not starting with '.' or '-', at most 100 bytes)");
}

}  // namespace

void readField(const Node& parent, const std::string& key, FolderNameView& v) {
  v.name = parent.textOr(key, v.name);  // not text: reported, and the file's name is checked instead
  checkFolderName(parent, key, v.name);
}

void readField(const Node& parent, const std::string& key, ProfileView& v) {
  if (!v.alternative.empty() && parent.has(key) == parent.has(v.alternative))
    parent.error(fmt::format("give exactly one of '{}' (an external profile) and '{}' (set by the driver)", key,
                             v.alternative));
  if (!parent.has(key)) {
    v.profile = control::ReferenceProfile(v.initial);
    return;
  }
  v.profile = v.quantity == ProfileQuantity::Speed ? readProfile<ProfileQuantity::Speed>(parent.child(key), v.initial)
                                                   : readProfile<ProfileQuantity::YawRate>(parent.child(key), v.initial);
}

void readField(const Node& parent, const std::string& key, ViewListView& v) {
  const Node views = parent.child(key);
  v.views.clear();
  for (std::size_t i = 0; i < views.size(); ++i) {
    const Node view = views.element(i);
    v.views.push_back(view.asText());
    if (view.isScalar()) checkView(view);
  }
  if (!views.isSequence() || v.views.empty()) views.error("expected a list of view names, e.g. [side, three-quarter]");
}

void readField(const Node& parent, const std::string&, DisturbancesView& v) {
  v.disturbances = readDisturbances(parent, v.driver, v.duration);
}

namespace {

// ---- the checks that relate keys to one another, to the run's duration or to other files ----

void checkSubject(const Node& n, const anthropometry::Subject& s) {
  if (!std::isfinite(s.height) || !std::isfinite(s.mass)) return;  // reported
  // Height and mass each in range can still make no human (BMI); reported here, with the file's
  // line, rather than when the model is built.
  try {
    anthropometry::checkSubject(s, "height_m", "mass_kg");
  } catch (const InputError& e) {
    for (const Diagnostic& d : e.diagnostics()) n.errorAt(d.key, d.message);
  }
}

void checkDriver(const Node& n, DriverSpec& d, double duration) {
  for (const auto& [key, path] : {std::pair<const char*, std::string*>{"posture", &d.postureFile},
                                  {"joints", &d.jointsFile}, {"interface", &d.interfaceFile}})
    if (path->empty()) *path = dataPath(fmt::format("bodies/driver-{}.yaml", key));
  if (d.musclesFile.empty()) d.musclesFile = dataPath("bodies/muscles-gait10dof18musc.yaml");
  if (d.model == model::DriverKind::Segmented && d.motionFile.empty())
    n.errorAt("motion", "a segmented driver needs a motion file (e.g. ../motions/still.yaml)");
  if (d.model == model::DriverKind::Rigid && n.has("motion"))
    n.warningAt("motion", "a rigid driver does not move: the motion file is ignored");
  if (n.has("motion_table") && !d.motionFile.empty() && !motion::isOpenSimTableFile(d.motionFile))
    n.warningAt("motion_table", "the motion is a YAML file, not an OpenSim .mot/.sto table: driver.motion_table is ignored");
  if (d.model == model::DriverKind::Rigid && n.has("balance") && d.balance == driver::BalanceKind::Active)
    n.warningAt("balance", "a rigid driver has no joints to balance on: driver.balance is ignored");
  if (!d.stepOff) return;
  if (d.model == model::DriverKind::Rigid) {
    n.errorAt("step_off", "a rigid driver is welded to the chassis and cannot step off: use model: segmented");
    d.stepOff.reset();
    return;
  }
  const driver::StepOffSpec& s = *d.stepOff;
  if (s.time + s.secondFootDelay >= duration)
    n.child("step_off").errorAt("time_s", fmt::format("the second foot would leave at {:g} s (time_s + "
                                                      "second_foot_after_s), not before the run ends at duration_s "
                                                      "= {:g} s", s.time + s.secondFootDelay, duration));
}

/// The checks of `safety` that relate its keys to one another or to the set-point (a fault's time is declared
/// within the run: control/vehicle_fault_settings.h).
void checkSafety(const Node& n, const SafetySpec& s, const SetpointSpec& setpoint) {
  const control::SpeedLimiterSettings& b = s.tiltBack;
  if (b.onsetMargin >= b.speedLimit)
    n.section("tilt_back").errorAt("onset_below_limit_m_per_s",
                                   fmt::format("the tilt must begin above standstill: expected less than the speed "
                                               "limit ({:g} m/s), found {:g}", b.speedLimit, b.onsetMargin));
  if (s.enabled && b.enabled && !setpoint.driverAssigned)
    n.section("tilt_back").errorAt(
        "enabled", "tilt-back slows a rider through the lean set-point (setpoint.driver_lean); with an external "
                   "speed profile use the profile's own limit");
  // Settings that contradict each other: refused, not left to the run to find out.
  if (s.enabled && n.has("detectors") && s.detectors.empty())
    n.errorAt("detectors", "an empty list leaves no panic detector to brake while safety is on: list at least one "
                           "(absolute, relative, rate), or set safety.enabled: false to only record them");
  if (s.enabled && b.enabled && s.pitchShutdown.enabled && b.maxTilt >= s.pitchShutdown.backward)
    n.section("tilt_back").errorAt(
        "max_tilt_deg", fmt::format("a tilt-back of {:g}° reaches the backward pitch shutdown at {:g}°: the limiter "
                                    "would drive the vehicle into its own shutdown; expected less",
                                    b.maxTilt / units::kDegree, s.pitchShutdown.backward / units::kDegree));
  if (s.enabled && b.enabled && b.maxTilt >= s.pitchLimit)
    n.section("tilt_back").errorAt(
        "max_tilt_deg", fmt::format("a tilt-back of {:g}° reaches the safety pitch limit at {:g}° (pitch_limit_deg), "
                                    "which would brake the vehicle to a stop; expected less",
                                    b.maxTilt / units::kDegree, s.pitchLimit / units::kDegree));
  if (!s.fault.enabled) return;
  const control::VehicleFaultSettings& f = s.fault;
  const Node fault = n.child("fault");
  if (f.restMargin >= f.stopWithin)
    fault.errorAt("rest_margin_s", fmt::format("expected less than stop_within_s ({:g} s), found {:g}", f.stopWithin,
                                               f.restMargin));
  if (f.action == control::SafetyAction::TiltBack || f.action == control::SafetyAction::SpeedCap)
    fault.errorAt("action", fmt::format("a fault stops the vehicle: expected brake_to_stop, controlled_shutdown or "
                                        "shutdown, found '{}'", nameOf(f.action)));
}

/// The checks of `controller` that relate its keys to one another: traction control's share falls
/// from 1 at the onset to 0 at the limit, so the onset must come first.
void checkController(const Node& n, const ControllerSpec& c) {
  const control::ProductControllerSettings& p = c.balance.product;
  if (p.slipRatioOnset >= p.slipRatioLimit)
    n.section("product").errorAt(
        "slip_onset_ratio", fmt::format("traction control starts cutting a wheel's drive at the onset and has cut "
                                        "it all at the limit: expected less than slip_limit_ratio ({:g}), found {:g}",
                                        p.slipRatioLimit, p.slipRatioOnset));
}

/// Snapshots after the end of the run are skipped (a warning); every_s, when given, is at least 0.01 s.
void checkSnapshots(const Node& s, SnapshotSpec& spec, double duration) {
  std::vector<double> kept;
  for (double t : spec.times) {
    if (t <= duration) kept.push_back(t);
    else
      s.warningAt("times_s",
                  fmt::format("snapshot at {:g} s is after the end of the run ({:g} s): skipped", t, duration));
  }
  spec.times = kept;
  // File names carry the time to 0.01 s: a shorter interval would name two pictures alike.
  if (spec.every > 0 && spec.every < 0.01) {
    s.errorAt("every_s", fmt::format("expected 0 (none) or a number in [0.01, 3600], found {:g}", spec.every));
    spec.every = 0;  // reported: no count from it
  }
  checkSnapshotCount(s, spec, duration);
}

/// A film frame size [px]: even, because yuv420p (the H.264 pixel format browsers play) stores colour
/// for 2x2 pixel blocks.
void checkEvenPixels(const Node& v, const std::string& key, int pixels) {
  if (v.has(key) && pixels % 2 != 0)
    v.errorAt(key, fmt::format("expected an even number of pixels (H.264 in yuv420p, which browsers play, stores "
                               "colour per 2x2 block), found {}", pixels));
}

/// outputs.video: drawn from the recorded configurations, so no more frames per second than samples.
void checkVideo(const Node& v, const VideoSpec& video, double rate, double duration) {
  if (video.fps > rate)
    v.errorAt("fps", fmt::format("{} frames per second is more than outputs.rate_Hz = {:g} recorded samples per "
                                 "second: frames would repeat samples (raise rate_Hz or lower fps)",
                                 video.fps, rate));
  const double frames = std::floor(duration * video.fps + 1e-9) + 1;
  if (video.fps > 0 && frames > kMaxVideoFrames)
    v.errorAt("fps", fmt::format("{} frames per second over the {:g} s run makes {:g} frames; at most {:g} are drawn "
                                 "(a lower fps, or a shorter run)",
                                 video.fps, duration, frames, kMaxVideoFrames));
  if (v.has("view") && v.child("view").isScalar()) checkView(v.child("view"));
  checkEvenPixels(v, "width_px", video.width);
  checkEvenPixels(v, "height_px", video.height);
}

void checkOutputs(const Node& n, OutputSpec& o, double duration) {
  if (std::isfinite(o.rate) && duration * o.rate > kMaxSamples)
    n.errorAt("rate_Hz", fmt::format("{:g} Hz over the {:g} s run records {:g} samples; at most {:g} (states.csv "
                                     "must stay readable by ridersim render)",
                                     o.rate, duration, duration * o.rate, kMaxSamples));
  if (n.has("snapshots")) checkSnapshots(n.child("snapshots"), o.snapshots, duration);
  if (n.has("frames")) {
    const Node f = n.child("frames");
    if (f.has("view") && f.child("view").isScalar()) checkView(f.child("view"));
    const double frames = std::floor(duration / o.frames.every) + 1;
    if (std::isfinite(o.frames.every) && frames > kMaxFrames)
      f.errorAt("every_ms", fmt::format("{:g} ms over the {:g} s run makes {:g} frames; at most {:g} are drawn (a "
                                        "longer interval, or a shorter run)",
                                        o.frames.every / units::kMillisecond, duration, frames, kMaxFrames));
  }
  if (n.has("video")) checkVideo(n.child("video"), o.video, o.rate, duration);
}

LoadedScenario readScenario(yaml::Document& doc, const std::vector<ScenarioOverride>& overrides) {
  for (const ScenarioOverride& o : overrides) doc.set(o.key, o.value);
  const Node root = doc.root();
  LoadedScenario out;
  Scenario& s = out.scenario;
  s.sourceFile = doc.file();
  s.overrides = overrides;
  s.name = fs::path(doc.file()).stem().string();
  fields::read(root, s);
  if (!root.has("name")) checkFolderName(root, "name", s.name);
  // A bad duration is reported once; later checks against it use the largest allowed one.
  const double duration = s.runEnd();
  checkSubject(root.child("subject"), s.subject);
  checkDriver(root.child("driver"), s.driver, duration);
  checkSafety(root.section("safety"), s.safety, s.setpoint);
  checkController(root.section("controller"), s.controller);
  checkOutputs(root.section("outputs"), s.outputs, duration);
  if (s.outputs.contactForces && s.driver.model == model::DriverKind::Rigid)
    root.section("outputs").warningAt("contact_forces", "a rigid driver has no joints and no muscles: "
                                                        "outputs.contact_forces is ignored");

  for (const auto& [section, key] : {std::pair<const char*, const char*>{"subject", "height_m"},
                                     {"vehicle", "file"}, {"driver", "posture"}, {"controller", "poles"}})
    if (root.section(section).has(key)) s.places[std::string(section) + "." + key] = root.section(section).placeOf(key);
  if (root.has("ground")) s.places["ground"] = root.placeOf("ground");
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

}  // namespace ridersim::scenario

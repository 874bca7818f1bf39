#include "motion/motion_loader.h"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "core/units.h"
#include "core/yaml_reader.h"

namespace ridersim::motion {

namespace {

using yaml::Node;
using yaml::Range;

const std::vector<std::string> kSegmentTypes{"hold", "smooth_step", "ramp", "sine", "table"};

/// Largest joint excursion from the reference posture accepted in a motion file [deg]: beyond it no
/// human joint of the three goes (knee flexion ~150°, elbow ~150°, hip ~130° from standing).
constexpr double kMaxFlexionChangeDeg = 150.0;

Range angleRange() { return Range::closed(-kMaxFlexionChangeDeg, kMaxFlexionChangeDeg); }

/// A segment's duration, blend or fade [s]: from a millisecond (the controller's period; anything shorter
/// is a jump the integrator must resolve) to an hour (the longest run).
const Range kDuration = Range::closed(1e-3, 3600);
/// Table times [s] within the longest run, at least a millisecond apart.
const Range kTableTime = Range::closed(0, 3600);
constexpr double kMinTableStep = 1e-3;

std::unique_ptr<TrajectorySegment> readSegment(const Node& item, double start) {
  if (!item.isMap() || item.size() != 1) {
    item.error(fmt::format("expected one segment written as a map with one key, one of {}",
                           "hold, smooth_step, ramp, sine, table"));
    return nullptr;
  }
  const std::string type = item.keys().front();
  item.onlyKeys(kSegmentTypes);
  const Node p = item.child(type);
  const double deg = units::kDegree;
  if (type == "hold") {
    p.onlyKeys({"duration_s"});
    const double d = p.number("duration_s", kDuration);
    return std::isfinite(d) ? makeHold(start, d) : nullptr;
  }
  if (type == "smooth_step") {
    p.onlyKeys({"duration_s", "to_deg"});
    const double d = p.number("duration_s", kDuration);
    const double to = p.number("to_deg", angleRange(), deg);
    return std::isfinite(d + to) ? makeSmoothStep(start, to, d) : nullptr;
  }
  if (type == "ramp") {
    p.onlyKeys({"duration_s", "to_deg", "blend_s"});
    const double d = p.number("duration_s", kDuration);
    const double to = p.number("to_deg", angleRange(), deg);
    const double blend = p.numberOr("blend_s", 0.2 * d, kDuration);
    if (std::isfinite(d) && std::isfinite(blend) && blend > 0.5 * d) {
      p.errorAt("blend_s", fmt::format("must be at most half the duration ({:g} s), found {:g}", 0.5 * d, blend));
      return nullptr;
    }
    return std::isfinite(d + to + blend) ? makeRamp(start, to, d, blend) : nullptr;
  }
  if (type == "sine") {
    p.onlyKeys({"duration_s", "amplitude_deg", "period_s", "phase_deg", "fade_s"});
    const double d = p.number("duration_s", kDuration);
    const double a = p.number("amplitude_deg", angleRange(), deg);
    const double period = p.number("period_s", Range::closed(0.05, 3600));
    const double phase = p.numberOr("phase_deg", 0.0, Range::closed(-360, 360), deg);
    const double fade = p.numberOr("fade_s", std::fmin(0.5 * d, period), kDuration);
    if (std::isfinite(d) && std::isfinite(fade) && fade > 0.5 * d) {
      p.errorAt("fade_s", fmt::format("must be at most half the duration ({:g} s), found {:g}", 0.5 * d, fade));
      return nullptr;
    }
    if (std::isfinite(start + a) && std::abs(start + a) > kMaxFlexionChangeDeg * deg)
      p.errorAt("amplitude_deg", "the sine would take the joint beyond ±150° from the reference posture");
    return std::isfinite(d + a + period + phase + fade) ? makeSine(start, a, period, phase, d, fade) : nullptr;
  }
  if (type == "table") {
    p.onlyKeys({"time_s", "angle_deg"});
    const std::vector<double> t = p.numbers("time_s", kTableTime);
    const std::vector<double> q = p.numbers("angle_deg", angleRange(), deg);
    if (t.size() != q.size()) {
      p.error(fmt::format("time_s has {} entries but angle_deg has {}", t.size(), q.size()));
      return nullptr;
    }
    if (t.size() < 2) {
      p.error("a table needs at least two points");
      return nullptr;
    }
    for (std::size_t i = 0; i < t.size(); ++i)
      if (!std::isfinite(t[i]) || !std::isfinite(q[i])) return nullptr;  // already reported
    if (t.front() != 0.0) {
      p.errorAt("time_s", fmt::format("must start at 0 (time from the start of the segment), found {:g}", t.front()));
      return nullptr;
    }
    for (std::size_t i = 1; i < t.size(); ++i)
      if (!(t[i] >= t[i - 1] + kMinTableStep)) {
        p.errorAt("time_s", fmt::format("times must increase by at least {:g} s: entry {} ({:g} s) follows {:g} s",
                                        kMinTableStep, i, t[i], t[i - 1]));
        return nullptr;
      }
    if (std::abs(q.front() - start) > 1e-9) {
      p.errorAt("angle_deg", fmt::format("starts at {:g}° but the joint is at {:g}° when the table begins",
                                         q.front() / deg, start / deg));
      return nullptr;
    }
    return makeTable(t, q);
  }
  return nullptr;  // unknown type: reported by onlyKeys
}

JointTrajectory readTrajectory(const Node& list) {
  JointTrajectory trajectory(0.0);
  if (!list.isSequence()) {
    list.error("expected a list of segments (hold, smooth_step, ramp, sine, table)");
    return trajectory;
  }
  for (std::size_t i = 0; i < list.size(); ++i)
    if (auto segment = readSegment(list.element(i), trajectory.endAngle())) trajectory.append(std::move(segment));
  return trajectory;
}

void readJoints(const Node& joints, MotionProfile& profile) {
  std::vector<std::string> allowed;
  for (ActuatedJoint j : kActuatedJoints) {
    allowed.push_back(jointName(j));
    for (Side s : kBothSides) allowed.push_back(fmt::format("{}_{}", jointName(j), sideName(s)));
  }
  allowed.push_back("ankle_lean");
  joints.onlyKeys(allowed);
  if (joints.has("ankle_lean")) profile.ankleLean = readTrajectory(joints.child("ankle_lean"));
  for (ActuatedJoint j : kActuatedJoints) {
    const std::string both = jointName(j);
    for (Side s : kBothSides) {
      const std::string one = fmt::format("{}_{}", both, sideName(s));
      if (joints.has(both) && joints.has(one)) {
        joints.errorAt(one, fmt::format("'{}' already sets both sides; give either '{}' or '{}_left'/'{}_right'",
                                        both, both, both, both));
        continue;
      }
      if (joints.has(one)) profile.trajectory(j, s) = readTrajectory(joints.child(one));
    }
    if (joints.has(both)) {
      const JointTrajectory t = readTrajectory(joints.child(both));
      for (Side s : kBothSides) profile.trajectory(j, s) = t;
    }
  }
}

MotionProfile readProfile(yaml::Document& doc) {
  const Node root = doc.root();
  root.onlyKeys({"description", "joints"});
  MotionProfile profile;
  profile.sourceFile = doc.file();
  profile.name = std::filesystem::path(doc.file()).stem().string();
  profile.description = root.textOr("description", "");
  if (root.has("joints")) {
    const Node joints = root.child("joints");
    if (joints.isMap())
      readJoints(joints, profile);
    else if (joints.valid())
      joints.error("expected a map from joint names (knee, hip, elbow, knee_left, ...) to segment lists");
  }
  doc.finish();
  return profile;
}

}  // namespace

MotionProfile loadMotionProfile(const std::string& file, const MotionTableSettings& table) {
  if (isOpenSimTableFile(file)) return motionFromTable(readOpenSimTable(file), table);
  return yaml::readFile(file, readProfile);
}

MotionProfile parseMotionProfile(const std::string& text, const std::string& name) {
  return yaml::readText(text, name, readProfile);
}

}  // namespace ridersim::motion

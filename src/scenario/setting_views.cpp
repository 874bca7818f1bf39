#include "scenario/setting_views.h"

#include <fmt/format.h>

#include "anthropometry/segment.h"
#include "core/diagnostics.h"
#include "core/field_one_of.h"
#include "core/units.h"
#include "core/yaml_vec3.h"
#include "scenario/disturbance_items.h"

namespace ridersim::scenario {

namespace {

/// A profile's file unit per SI unit: speeds are in m/s, yaw rates in degrees per second.
double fileUnitOf(ProfileQuantity q) { return q == ProfileQuantity::Speed ? 1.0 : units::kDegree; }

nlohmann::json segmentJson(const model::SegmentRef& s) { return anthropometry::segmentName(s.kind, s.side); }

nlohmann::json forceJson(const model::ExternalForceSpec& f) {
  nlohmann::json j = {{"force_N", f.pulse.magnitude}, {"start_s", f.pulse.start}, {"rise_s", f.pulse.rise},
                      {"hold_s", f.pulse.hold},      {"fall_s", f.pulse.fall},   {"segment", segmentJson(f.segment)},
                      {"direction", std::string(nameOf(f.direction))}};
  if (f.pointName.empty()) j["point_m"] = f.point;
  else j["point"] = f.pointName;
  if (f.direction == model::ForceDirection::Ground) j["direction"] = f.groundDirection;
  return {{std::string(nameOf(f.kind)), j}};
}

nlohmann::json payloadJson(const model::PayloadSpec& p) {
  const nlohmann::json to = p.mount == model::PayloadMount::Segment ? segmentJson(p.segment)
                                                              : nlohmann::json(std::string(nameOf(p.mount)));
  return {{"payload", {{"mass_kg", p.mass}, {"attached_to", to}, {"position_m", p.position}}}};
}

}  // namespace

// ---- the readers of the values that need nothing of the loader ----

void readField(const yaml::Node& parent, const std::string& key, GainsView& v) {
  const yaml::Node g = parent.child(key);
  if (g.isScalar() && g.asText() == "design") return;  // designed at start-up
  const std::vector<double> values = parent.numbers(key, yaml::Range::closed(-1e6, 1e6));
  if (values.size() != 4)
    parent.errorAt(key, fmt::format("expected 'design' or a list of 4 gains [N·m/rad, N·m/rad, N·m·s/rad, "
                                    "N·m·s/rad], found {} values", values.size()));
  else
    v.gains = std::array<double, 4>{values[0], values[1], values[2], values[3]};
}

void readField(const yaml::Node& parent, const std::string& key, PolesView& v) {
  const std::string where = "controller." + key;
  try {
    v.poles = control::parsePoles(parent.text(key), where);
    control::validatePoles(v.poles, where);
  } catch (const InputError& e) {
    parent.errorAt(key, e.diagnostics().front().message);
  }
}

void readField(const yaml::Node& parent, const std::string& key, StepView& v) {
  const yaml::Node step = parent.child(key);
  if (step.isScalar() && step.asText() == "auto") return;
  v.step = parent.number(key, kFixedStepRange);
}

void readField(const yaml::Node& parent, const std::string& key, Vec3View& v) {
  const SimTK::Vec3 p = yaml::vec3(parent, key, v.range);
  v.value = {p[0], p[1], p[2]};
}

void readField(const yaml::Node& parent, const std::string& key, DirectionView& v) {
  const yaml::Node d = parent.child(key);
  if (d.isScalar()) {
    const std::optional<model::ForceDirection> dir = parseName<model::ForceDirection>(d.asText());
    if (!dir) d.error("expected forward, backward, left, right (relative to the vehicle's heading at the start) or a "
                      "vector [x, y, z] in Ground");
    v.direction = dir.value_or(v.direction);
    return;
  }
  const SimTK::Vec3 g = yaml::vec3(parent, key, yaml::Range::closed(-1e3, 1e3));
  if (!g.isFinite()) return;
  if (g.norm() < 1e-9) {
    d.error("expected a direction: the vector [x, y, z] has no length");
    return;
  }
  const SimTK::Vec3 u = g / g.norm();
  v.direction = model::ForceDirection::Ground;
  v.ground = {u[0], u[1], u[2]};
}

// ---- the writers ----

nlohmann::json fieldJson(const FolderNameView& v) { return v.name; }

nlohmann::json fieldJson(const ProfileView& v) {
  // The corners of the profile as a table (time_s, value in the file's unit): how it ran, whatever
  // segments gave it.
  nlohmann::json times = nlohmann::json::array(), values = nlohmann::json::array();
  for (const auto& [t, value] : v.profile.corners()) {
    times.push_back(t);
    values.push_back(value / fileUnitOf(v.quantity));
  }
  return {{"time_s", times}, {"value", values}};
}

nlohmann::json fieldJson(const GainsView& v) {
  return v.gains ? nlohmann::json(*v.gains) : nlohmann::json("design");
}

nlohmann::json fieldJson(const PolesView& v) {
  nlohmann::json out = nlohmann::json::array();
  for (const control::Pole& p : v.poles) out.push_back({p.real(), p.imag()});
  return out;
}

nlohmann::json fieldJson(const StepView& v) { return v.step > 0 ? nlohmann::json(v.step) : nlohmann::json("auto"); }

nlohmann::json fieldJson(const ViewListView& v) { return v.views; }

nlohmann::json fieldJson(const Vec3View& v) { return v.value; }

nlohmann::json fieldJson(const DirectionView& v) {
  return v.direction == model::ForceDirection::Ground ? nlohmann::json(v.ground) : nlohmann::json(std::string(nameOf(v.direction)));
}

nlohmann::json fieldJson(const DisturbancesView& v) {
  nlohmann::json out = nlohmann::json::array();
  for (const model::ExternalForceSpec& f : v.disturbances.forces) out.push_back(forceJson(f));
  for (const model::PayloadSpec& p : v.disturbances.payloads) out.push_back(payloadJson(p));
  return out;
}

namespace {

template <ProfileQuantity Q>
void listSegmentKeys(const std::string& prefix, std::vector<fields::KeyRow>& rows) {
  fields::listOneOfKeys<HoldSegment<Q>, RampSegment<Q>, StepSegment<Q>, TableSegment<Q>>(prefix, rows);
}

}  // namespace

void listFieldKeys(const ProfileView& v, const std::string& prefix, std::vector<fields::KeyRow>& rows) {
  if (v.quantity == ProfileQuantity::Speed) listSegmentKeys<ProfileQuantity::Speed>(prefix, rows);
  else listSegmentKeys<ProfileQuantity::YawRate>(prefix, rows);
}

void listFieldKeys(const DisturbancesView&, const std::string& prefix, std::vector<fields::KeyRow>& rows) {
  fields::listOneOfKeys<PushItem, GustItem, PayloadItem>(prefix, rows);
}

std::string fieldKind(const FolderNameView*) { return "text: a plain folder name (no '/', not starting with '.' or '-', at most 100 bytes)"; }
std::string fieldKind(const ProfileView*) { return "list of segments: hold, ramp, step, table"; }
std::string fieldKind(const GainsView*) { return "design, or a list of 4 gains [N·m/rad, N·m/rad, N·m·s/rad, N·m·s/rad]"; }
std::string fieldKind(const PolesView*) { return "text: four poles, complex ones in conjugate pairs (-5 ± 1.02i, ...)"; }
std::string fieldKind(const StepView*) { return "auto, or " + kFixedStepRange.describe(); }
std::string fieldKind(const ViewListView*) { return "list of camera views: side, front, three-quarter, top, follow"; }
std::string fieldKind(const Vec3View* v) { return "list of 3 numbers [x, y, z], each " + v->range.describe(); }
std::string fieldKind(const DirectionView*) { return "forward, backward, left, right, or a vector [x, y, z] in Ground"; }
std::string fieldKind(const DisturbancesView*) { return "list of push, gust or payload (src/model/README.md, \"Disturbances\")"; }

}  // namespace ridersim::scenario

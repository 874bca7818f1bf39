#include "anthropometry/segment.h"

#include <stdexcept>

#include <fmt/format.h>

#include "anthropometry/segment_set.h"
#include "anthropometry/subject.h"

namespace ridersim::anthropometry {

std::string kindName(SegmentKind kind) {
  switch (kind) {
    case SegmentKind::Pelvis: return "Pelvis";
    case SegmentKind::Torso: return "Torso";
    case SegmentKind::Neck: return "Neck";
    case SegmentKind::Head: return "Head";
    case SegmentKind::UpperArm: return "UpperArm";
    case SegmentKind::Forearm: return "Forearm";
    case SegmentKind::Hand: return "Hand";
    case SegmentKind::Thigh: return "Thigh";
    case SegmentKind::Calf: return "Calf";
    case SegmentKind::Foot: return "Foot";
  }
  return "?";
}

std::string segmentName(SegmentKind kind, std::optional<Side> side) {
  if (!side) return kindName(kind);
  return (*side == Side::Left ? "L_" : "R_") + kindName(kind);
}

const SimTK::Vec3& Segment::landmark(const std::string& wanted) const {
  for (const Landmark& l : landmarks)
    if (l.name == wanted) return l.position;
  throw std::out_of_range(fmt::format("segment {} has no landmark '{}'", name(), wanted));
}

const std::vector<std::pair<SegmentKind, std::optional<Side>>>& segmentOrder() {
  using K = SegmentKind;
  static const std::vector<std::pair<SegmentKind, std::optional<Side>>> order = {
      {K::Pelvis, kMidline},   {K::Torso, kMidline},        {K::Neck, kMidline},
      {K::Head, kMidline},     {K::UpperArm, Side::Left},   {K::Forearm, Side::Left},
      {K::Hand, Side::Left},   {K::UpperArm, Side::Right},  {K::Forearm, Side::Right},
      {K::Hand, Side::Right},  {K::Thigh, Side::Left},      {K::Calf, Side::Left},
      {K::Foot, Side::Left},   {K::Thigh, Side::Right},     {K::Calf, Side::Right},
      {K::Foot, Side::Right}};
  return order;
}

double SegmentSet::totalMass() const {
  double m = 0;
  for (const Segment& s : segments) m += s.mass;
  return m;
}

int SegmentSet::indexOf(SegmentKind kind, std::optional<Side> side) const {
  for (std::size_t i = 0; i < segments.size(); ++i)
    if (segments[i].kind == kind && segments[i].side == side) return static_cast<int>(i);
  throw std::out_of_range("no segment " + segmentName(kind, side) + " in the segment set");
}

const Segment& SegmentSet::get(SegmentKind kind, std::optional<Side> side) const {
  return segments[indexOf(kind, side)];
}

Sex parseSex(const std::string& text, const std::string& key) {
  if (const std::optional<Sex> sex = parseName<Sex>(text)) return *sex;
  throw InputError(key, fmt::format("'{}' is not a sex the tables know; expected {}", text,
                                    joinNames(namesOf<Sex>())));
}

}  // namespace ridersim::anthropometry

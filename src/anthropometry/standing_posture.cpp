#include "anthropometry/standing_posture.h"

namespace ridersim::anthropometry {

std::vector<SimTK::Vec3> uprightOrigins(const SegmentSet& set) {
  std::vector<SimTK::Vec3> origin(set.segments.size(), SimTK::Vec3(0));
  // Segments come after their parents (SegmentSet's order), so one pass suffices.
  for (std::size_t i = 0; i < set.segments.size(); ++i) {
    const Segment& s = set.segments[i];
    if (s.parent >= 0) origin[i] = origin[s.parent] + s.jointInParent;
  }
  // Put the soles on the floor.
  const int foot = set.indexOf(SegmentKind::Foot, Side::Left);
  const double soleY = origin[foot][1] + set.segments[foot].landmark("sole_centre")[1];
  for (SimTK::Vec3& p : origin) p[1] -= soleY;
  return origin;
}

std::vector<SimTK::Vec3> uprightComs(const SegmentSet& set) {
  std::vector<SimTK::Vec3> com = uprightOrigins(set);
  for (std::size_t i = 0; i < com.size(); ++i) com[i] += set.segments[i].com;
  return com;
}

}  // namespace ridersim::anthropometry

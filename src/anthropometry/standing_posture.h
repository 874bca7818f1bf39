#pragma once
// Where a SegmentSet's segments are in the upright anatomical posture (standing straight, arms
// hanging, feet flat): every segment frame parallel to Ground, so positions are sums of joint
// offsets. Frame: origin on the floor below the midpoint of the hip joint centres, x forward, y up,
// z to the subject's right.

#include <vector>

#include "anthropometry/segment_set.h"

namespace ridersim::anthropometry {

/// Origin (proximal joint centre) of every segment, indexed like SegmentSet::segments [m].
std::vector<SimTK::Vec3> uprightOrigins(const SegmentSet& set);

/// COM of every segment in the upright posture [m].
std::vector<SimTK::Vec3> uprightComs(const SegmentSet& set);

}  // namespace ridersim::anthropometry

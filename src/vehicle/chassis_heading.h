#pragma once
// The vehicle's heading on the ground: the chassis' forward (x) axis with its vertical part removed.
// The chassis pitches about its own z axis, so while it is anywhere near upright its x axis keeps a
// horizontal part; the heading is what "forward", "speed along the path" and "yaw" are measured by.

#include "core/simbody.h"

namespace ridersim::vehicle {

/// The unit horizontal part of R_GC's x axis [Ground]; Ground's x if it has none (chassis on its nose).
inline SimTK::Vec3 chassisHeadingOnGround(const SimTK::Rotation& R_GC) {
  const SimTK::Vec3 x = R_GC.x();
  const SimTK::Vec3 h(x[0], 0, x[2]);
  return h.norm() > 0 ? h / h.norm() : SimTK::Vec3(1, 0, 0);
}

}  // namespace ridersim::vehicle

#pragma once
// A left and a right value as the controller's arrays hold them (indexed by sideIndex()), for the
// tests of the torques it shares between the wheels.

#include <array>

#include "core/side.h"

namespace ridersim::testing {

inline std::array<double, 2> bySide(double left, double right) {
  std::array<double, 2> v{};
  v[sideIndex(Side::Left)] = left;
  v[sideIndex(Side::Right)] = right;
  return v;
}

}  // namespace ridersim::testing

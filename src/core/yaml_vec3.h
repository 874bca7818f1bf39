#pragma once
// Reading a 3-vector ([x, y, z]) from a YAML map: a point, a direction or three radii in a data file.

#include <string>
#include <vector>

#include "core/simbody.h"
#include "core/yaml_reader.h"

namespace ridersim::yaml {

/// The list `key` of `n` as a Vec3, each element checked against `range` and times `toSI`.
/// Records an error (and returns NaNs) unless it holds exactly 3 numbers.
inline SimTK::Vec3 vec3(const Node& n, const std::string& key, const Range& range,
                        double toSI = 1.0) {
  const std::vector<double> v = n.numbers(key, range, toSI);
  if (v.size() != 3) {
    if (n.has(key) && n.child(key).isSequence())
      n.errorAt(key, "expected a list of 3 numbers [x, y, z], found " + std::to_string(v.size()));
    return SimTK::Vec3(SimTK::NaN);
  }
  return SimTK::Vec3(v[0], v[1], v[2]);
}

}  // namespace ridersim::yaml

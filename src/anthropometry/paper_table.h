#pragma once
// The paper's Table III (bodies/driver-paper.yaml): the 70 kg driver's segments as printed.

#include <string>
#include <vector>

#include "core/simbody.h"

namespace ridersim::anthropometry {

struct PaperSegment {
  std::string name;       ///< Table III's name, e.g. "L_Thigh"
  SimTK::Vec3 com;        ///< [m] in the paper's reference posture, origin on the wheel axle
  double mass = 0;        ///< [kg]
  SimTK::Vec3 inertia;    ///< principal moments Jx, Jy, Jz about the COM [kg·m²]
};

struct PaperTable {
  std::string name, title, file;
  std::string geometryTable;  ///< table whose segment geometry (lengths, joints) is used
  double stature = 0;         ///< [m] stature at which that geometry is scaled
  std::vector<PaperSegment> segments;  ///< in file order
};

/// Reads a file of format fixed-segments; throws InputError listing every problem (a missing or
/// unknown segment, a missing value, ...).
PaperTable loadPaperTable(const std::string& file);
PaperTable parsePaperTable(const std::string& text, const std::string& name);

}  // namespace ridersim::anthropometry

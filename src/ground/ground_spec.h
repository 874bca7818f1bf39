#pragma once
// The ground the vehicle rides on, as data (bodies/grounds/*.yaml, ground_loader.h). Frame: Ground's,
// x forward along the path the scenarios ride, y up, z to the right; the vehicle starts at x = 0.
//
// The surface height is
//     h(x, z) = H(x) + c(x)·z + (the height features at x, z)
// where H is the integral of the longitudinal grade g(x) (H(0) = 0) and c the cross slope, both
// interpolated linearly between their points and constant beyond the ends, so the surface is smooth
// (C¹) wherever no feature is: a grade change is a vertical curve, as roads are built. Features add
// steps (kerbs), potholes and bumps; friction zones change mu where they lie.

#include <string>
#include <vector>

#include "core/named_enum.h"

namespace ridersim::ground {

/// A quantity given at points along x, linear between them and constant beyond the ends.
struct ProfilePoint {
  double x = 0;      ///< [m]
  double value = 0;  ///< rise over run [-] (the file gives percent)
};

/// A region with its own tire-road friction (wet tiles, ice), covering x0 <= x <= x1, z0 <= z <= z1.
struct FrictionZone {
  std::string name;
  double x0 = 0, x1 = 0;  ///< [m]
  double z0 = 0, z1 = 0;  ///< [m]
  double muStatic = 0;    ///< replaces the tire set's mu_s on this patch
  double muDynamic = 0;   ///< replaces mu_d
};

/// A change of height across the path, between z0 and z1:
/// - Step: the surface is `height` higher (lower if negative) for x >= x, a sharp edge (a kerb);
/// - Pothole: `height` (negative) deep for x <= x' <= x + length, sharp edges on both sides;
/// - Bump: a raised cosine of `height` and base `length` starting at x (a speed bump), smooth.
struct HeightFeature {
  enum class Shape { Step, Pothole, Bump };
  Shape shape = Shape::Step;
  double x = 0;       ///< [m] where it starts
  double height = 0;  ///< [m], up positive
  double length = 0;  ///< [m] (pothole, bump)
  double z0 = -1e9, z1 = 1e9;  ///< [m] its extent across the path (default: all of it)
};

struct GroundSpec {
  std::string name;
  std::string sourceFile;  ///< empty for the flat default
  std::vector<ProfilePoint> grade;       ///< dH/dx; empty: level
  std::vector<ProfilePoint> crossSlope;  ///< dh/dz (positive: higher on the right); empty: none
  std::vector<FrictionZone> frictionZones;  ///< the first that holds a point applies there
  std::vector<HeightFeature> features;

  /// The plane y = 0 with the tire set's friction everywhere.
  bool flat() const { return grade.empty() && crossSlope.empty() && frictionZones.empty() && features.empty(); }
};

}  // namespace ridersim::ground

namespace ridersim {

/// A feature's shape as ground files and summary.json spell it.
template <>
struct EnumNames<ground::HeightFeature::Shape> {
  static constexpr std::array<std::pair<ground::HeightFeature::Shape, std::string_view>, 3> table{
      {{ground::HeightFeature::Shape::Step, "step"},
       {ground::HeightFeature::Shape::Pothole, "pothole"},
       {ground::HeightFeature::Shape::Bump, "bump"}}};
};

}  // namespace ridersim

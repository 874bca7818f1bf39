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

#include <cmath>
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

/// A change of height across the path, between z0 and z1. Its edges are lines in the ground plane at
/// `angle` from the across-path direction z, so that the feature is a function of the distance
///     d(x, z) = (x - x0)·cos(angle) - z·sin(angle)
/// from its first edge (the line through (x0, 0)), measured across the edges; a positive angle puts the
/// edge farther ahead on the right (z > 0): the left wheel meets it first, the right one
/// track·tan(angle) later. Lengths and ramp runs are along d.
/// - Step: the surface is `height` higher (lower if negative) for d >= 0 (a kerb, a step down); with
///   an entry run the height changes linearly over 0 <= d <= entryRun (a ramp), else sharply;
/// - Pothole: `height` (negative) deep for 0 <= d <= length, its first rim falling over entryRun and
///   its second rising over exitRun (0: sharp rims);
/// - Bump: a raised cosine of `height` and base `length` starting at d = 0 (a speed bump), smooth.
struct HeightFeature {
  enum class Shape { Step, Pothole, Bump };
  Shape shape = Shape::Step;
  double x = 0;       ///< [m] x0: where its first edge crosses the path's centre line z = 0
  double height = 0;  ///< [m], up positive
  double length = 0;  ///< [m] (pothole, bump), along d
  double z0 = -1e9, z1 = 1e9;  ///< [m] its extent across the path (default: all of it)
  double angle = 0;     ///< [rad] of the edges from the across-path direction, in (-pi/2, pi/2)
  double entryRun = 0;  ///< [m] the first edge's ramp along d (step, pothole); 0: a sharp edge
  double exitRun = 0;   ///< [m] the pothole's second edge's ramp; 0: a sharp edge

  /// d(x, z) [m]: the distance across the edges from the first one.
  double distance(double x, double z) const { return (x - this->x) * std::cos(angle) - z * std::sin(angle); }
  /// Where the feature ends along d: the top of a step's ramp (its edge if sharp), a pothole's or a
  /// bump's far side [m].
  double end() const { return shape == Shape::Step ? entryRun : length; }
  /// The x at which the line d = const crosses the line z = const [m].
  double xAt(double d, double z) const { return x + (d + z * std::sin(angle)) / std::cos(angle); }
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

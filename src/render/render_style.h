#pragma once
// How a scene looks: colours, ground, lighting, shadows. Everything here is a presentation choice with
// a default that reads well in print; none of it changes what is simulated.

#include <vector>

#include "core/simbody.h"

namespace ridersim::render {

/// Colours are RGB in [0, 1].
struct RenderStyle {
  SimTK::Vec3 background{0.93, 0.95, 0.98};
  /// Colour of geometry that asks for the default (DecorativeGeometry colour with red < 0).
  SimTK::Vec3 defaultColor{0.72, 0.72, 0.74};

  bool drawGround = true;
  double groundHeight = 0;       ///< ground plane y in Ground [m]
  /// The ground square reaches at least this far from the target in x and z [m]; with the depth cue on
  /// it reaches on until it has faded into the background.
  double groundHalfSize = 25;
  SimTK::Vec3 groundColor{0.86, 0.87, 0.85};
  double gridSpacing = 0.5;      ///< distance between grid lines [m]
  int majorGridEvery = 2;        ///< every n-th grid line is drawn darker (1 m with the defaults)
  SimTK::Vec3 gridColor{0.74, 0.75, 0.73};
  SimTK::Vec3 majorGridColor{0.62, 0.63, 0.61};
  /// Regions of a drawn ground surface in their own colour (friction zones), by zone index, cycled.
  std::vector<SimTK::Vec3> zoneColors{{0.58, 0.70, 0.86}, {0.86, 0.74, 0.56}, {0.66, 0.82, 0.62}};
  /// Outlines of a drawn ground surface's sharp edges (kerbs, pothole rims).
  SimTK::Vec3 edgeColor{0.36, 0.37, 0.35};

  /// Direction toward the (directional) key light, in Ground; the fill light comes from the mirror
  /// image in x and z.
  SimTK::Vec3 lightDirection{0.35, 1.0, 0.55};
  bool shadows = true;           ///< planar shadows of all geometry on the ground plane
  double shadowOpacity = 0.32;   ///< how much a shadow darkens the ground, in [0, 1]

  /// Depth cue: geometry fades toward the background colour with distance, from depthCueStart to
  /// depthCueEnd times the eye-to-target distance. Grid lines fade into the ground colour earlier,
  /// from gridFadeStart to gridFadeEnd times that distance (far grid lines would only alias).
  bool depthCue = true;
  double depthCueStart = 2.5;
  double depthCueEnd = 7.0;
  double gridFadeStart = 1.2;
  double gridFadeEnd = 2.5;

  double lineWidth = 2.0;        ///< width of lines with the default thickness [output pixels]
};

}  // namespace ridersim::render

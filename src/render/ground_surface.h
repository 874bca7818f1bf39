#pragma once
// The ground's surface as the renderer draws it: a triangle mesh sampled from a height function
// h(x, z) (y up), whatever made it, so that a new kind of ground feature is drawn without new drawing
// code. The renderer knows no ground file: the caller hands it the function (pictures/ground_field.h
// wraps the ground profile the tires use).
//
// Sampling. The square around the camera's target is cut into cells one grid spacing wide. A cell is
// halved (up to `maxDepth` times) while the height at its side midpoints or centre strays from the
// linear interpolation of its corners by more than `tolerance`, or while its nine samples lie in
// different zones: smooth ground stays coarse, curves and features are refined where they are. In a
// cell of the finest level, a side whose ends differ in height or zone is bisected down to
// `edgeWidth`; a jump of more than `minJump` across that width is a sharp edge (a kerb's face, a
// pothole's rim, at any angle to the axes). A cell crossed by one straight edge is cut along it into
// two polygons, each with the heights of its own side, joined by a vertical face; a zone boundary cuts
// it the same way without a face. (A cell holding an edge's end or corner, three or more crossings, is
// drawn from its corners: smeared over at most one finest cell.)
//
// Colours: the ground colour, or a zone's (RenderStyle::zoneColors, cycled), shaded by the slope of
// each face against the light so that a flat face keeps exactly its colour and a kerb's face or a
// grade reads by its shade. Grid lines follow the surface (draped over its refined cells, vertical at
// edges), and every sharp edge is outlined.

#include <functional>
#include <optional>
#include <vector>

#include "core/simbody.h"
#include "render/camera.h"
#include "render/render_style.h"

namespace ridersim::render {

/// What the ground is, as functions of a point (x, z) of Ground's horizontal plane.
struct SurfaceField {
  std::function<double(double x, double z)> height;  ///< [m], up
  /// A region drawn in its own colour (-1 or an empty function: the ground colour).
  std::function<int(double x, double z)> zone;
};

/// How finely the field is sampled (lengths in metres).
struct SurfaceSampling {
  int maxDepth = 3;          ///< halvings of a grid cell: finest cells 1/8 of the grid spacing
  double tolerance = 3e-4;   ///< height error that refines a cell [m]
  double edgeWidth = 5e-4;   ///< an edge is located to this width [m]
  double minJump = 1e-3;     ///< a height jump across edgeWidth beyond this is a sharp edge [m]
  double lineLift = 1e-3;    ///< grid lines are drawn this far above the surface, outlines 3 times as far [m]
};

/// The mesh and lines of the ground around one view: independent triangles with a colour per vertex
/// (drawn unlit: the shading is in the colour), and line segments as pairs of points.
struct GroundSurface {
  std::vector<float> positions;  ///< x, y, z per vertex, three vertices per triangle
  std::vector<float> colors;     ///< r, g, b per vertex
  std::vector<SimTK::Vec3> minorLines, majorLines;  ///< grid segments, endpoints in pairs
  std::vector<SimTK::Vec3> edgeLines;               ///< outlines of the sharp edges, in pairs
  /// The plane shadows fall on: the surface's tangent plane below the camera's target.
  SimTK::Vec3 shadowPoint{0};
  SimTK::Vec3 shadowNormal{0, 1, 0};
  int edgeCells = 0;  ///< finest cells cut by a sharp edge

  int triangleCount() const { return static_cast<int>(positions.size() / 9); }
};

/// The square of ground drawn for a camera: centred on the grid cell nearest its target, `cells`
/// grid spacings on each side (the ground reach of the style).
struct SurfaceSquare {
  double cx = 0, cz = 0;  ///< [m]
  int cells = 0;
  bool operator==(const SurfaceSquare& o) const { return cx == o.cx && cz == o.cz && cells == o.cells; }
};
SurfaceSquare surfaceSquare(const CameraSpec& camera, const RenderStyle& style);

/// The surface of `field` over surfaceSquare(camera, style), sampled as described above, its shadow
/// plane below the camera's target. Pictures whose cameras have the same square have the same mesh
/// (only the shadow plane differs: setShadowPlane).
GroundSurface buildGroundSurface(const SurfaceField& field, const CameraSpec& camera, const RenderStyle& style,
                                 const SurfaceSampling& sampling = {});

/// Sets `surface`'s shadow plane to the tangent plane of `field` below (x, z), from central differences
/// over a few centimetres; where those straddle a sharp edge (a slope beyond 1), the level plane there.
void setShadowPlane(const SurfaceField& field, double x, double z, GroundSurface& surface);

/// The height of the drawn surface at (x, z): the highest of its non-vertical triangles there, or
/// nothing outside the mesh.
std::optional<double> drawnHeightAt(const GroundSurface& surface, double x, double z);

/// The ground's reach from the target for `camera`: at least style.groundHalfSize and, with the depth
/// cue on, until the ground has faded into the background [m].
double groundReach(const RenderStyle& style, const CameraSpec& camera);

}  // namespace ridersim::render

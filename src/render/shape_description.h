#pragma once
// What a placed decoration is, as plain numbers: its kind and sizes (scale factors applied), for a
// drawer other than the OpenGL one (report.html's 3D replay draws the same shapes with three.js). The
// kinds are the ones the model decorates itself with; anything else is Other and left undrawn there.

#include "core/simbody.h"
#include "render/scene_drawer.h"

namespace ridersim::render {

struct ShapeDescription {
  enum class Kind {
    Box,        ///< size: half-lengths along D's x, y, z
    Cylinder,   ///< size: radius (x and z), half-height (y), as DecorativeCylinder runs along y
    Ellipsoid,  ///< size: radii along x, y, z (a sphere has three equal ones)
    Line,       ///< from, to: its end points in D
    Other,      ///< not described (frames, text, meshes, arrows, cones, tori, circles, points)
  };
  Kind kind = Kind::Other;
  SimTK::Vec3 size{0};
  SimTK::Vec3 from{0}, to{0};
};

/// The shape of `item` in its frame D (item.X_GD places D in Ground), with item.scale applied.
ShapeDescription describeShape(const PlacedGeometry& item);

}  // namespace ridersim::render

#pragma once
// Triangle meshes of the unit shapes the renderer draws, built once and scaled per geometry.
// Software OpenGL has no GLU here (linking GLU pulls in libGL), so the tessellation is our own.

#include <vector>

#include "core/simbody.h"

namespace ridersim::render {

/// Independent triangles: three vertices per triangle, a unit normal per vertex, counter-clockwise
/// seen from outside. Stored as floats, ready for glVertexPointer/glNormalPointer.
struct TriangleMesh {
  std::vector<float> positions;  ///< x, y, z per vertex
  std::vector<float> normals;    ///< x, y, z per vertex, unit length

  int vertexCount() const { return static_cast<int>(positions.size() / 3); }
  void addVertex(const SimTK::Vec3& position, const SimTK::Vec3& normal);
  /// A flat triangle; the normal follows the right-hand rule a -> b -> c.
  void addFlatTriangle(const SimTK::Vec3& a, const SimTK::Vec3& b, const SimTK::Vec3& c);
};

/// Sphere of radius 1 about the origin, `slices` around y (>= 3) and slices/2 stacks.
TriangleMesh unitSphere(int slices);

/// Closed cylinder of radius 1 along y from y = -1 to y = +1 (Simbody's convention: half-height 1).
TriangleMesh unitCylinder(int slices);

/// Closed cone with its base of radius 1 in the plane y = 0 and its apex at y = 1.
TriangleMesh unitCone(int slices);

/// Cube with half-lengths 1 about the origin.
TriangleMesh unitCube();

/// Torus about the z axis: centre-line radius `torusRadius`, tube radius `tubeRadius` [m].
TriangleMesh torus(double torusRadius, double tubeRadius, int slices);

/// A Simbody polygonal mesh, faces fanned into triangles with flat normals.
TriangleMesh fromPolygonalMesh(const SimTK::PolygonalMesh& mesh);

}  // namespace ridersim::render

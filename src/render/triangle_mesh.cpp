#include "render/triangle_mesh.h"

#include <algorithm>
#include <cmath>

namespace ridersim::render {

void TriangleMesh::addVertex(const SimTK::Vec3& position, const SimTK::Vec3& normal) {
  for (int k = 0; k < 3; ++k) {
    positions.push_back(static_cast<float>(position[k]));
    normals.push_back(static_cast<float>(normal[k]));
  }
}

void TriangleMesh::addFlatTriangle(const SimTK::Vec3& a, const SimTK::Vec3& b, const SimTK::Vec3& c) {
  const SimTK::Vec3 cross = (b - a) % (c - a);
  const double length = cross.norm();
  if (length < 1e-300) return;  // degenerate: nothing to see, and no normal to give it
  const SimTK::Vec3 n = cross / length;
  addVertex(a, n);
  addVertex(b, n);
  addVertex(c, n);
}

namespace {

// A point on a surface of revolution about y, from its profile (radius, height) and angle.
SimTK::Vec3 aroundY(double radius, double height, double angle) {
  return {radius * std::sin(angle), height, radius * std::cos(angle)};
}

// A quad a-b-c-d (counter-clockwise seen from outside) with a normal per corner.
void addSmoothQuad(TriangleMesh& mesh, const SimTK::Vec3 (&p)[4], const SimTK::Vec3 (&n)[4]) {
  static constexpr int kCorners[6] = {0, 1, 2, 0, 2, 3};
  for (int k : kCorners) mesh.addVertex(p[k], n[k]);
}

// A flat disc of radius 1 in the plane y = height, facing +y (up = true) or -y.
void addDisc(TriangleMesh& mesh, double height, bool up, int slices) {
  const SimTK::Vec3 centre(0, height, 0);
  for (int i = 0; i < slices; ++i) {
    const double a0 = 2 * SimTK::Pi * i / slices, a1 = 2 * SimTK::Pi * (i + 1) / slices;
    const SimTK::Vec3 p0 = aroundY(1, height, a0), p1 = aroundY(1, height, a1);
    if (up)
      mesh.addFlatTriangle(centre, p0, p1);
    else
      mesh.addFlatTriangle(centre, p1, p0);
  }
}

}  // namespace

TriangleMesh unitSphere(int slices) {
  slices = std::max(slices, 3);
  const int stacks = std::max(slices / 2, 2);
  TriangleMesh mesh;
  for (int j = 0; j < stacks; ++j) {
    const double t0 = SimTK::Pi * j / stacks, t1 = SimTK::Pi * (j + 1) / stacks;  // from the +y pole
    for (int i = 0; i < slices; ++i) {
      const double a0 = 2 * SimTK::Pi * i / slices, a1 = 2 * SimTK::Pi * (i + 1) / slices;
      const SimTK::Vec3 p[4] = {aroundY(std::sin(t0), std::cos(t0), a0), aroundY(std::sin(t1), std::cos(t1), a0),
                                aroundY(std::sin(t1), std::cos(t1), a1), aroundY(std::sin(t0), std::cos(t0), a1)};
      // On a unit sphere the normal is the position.
      addSmoothQuad(mesh, p, p);
    }
  }
  return mesh;
}

TriangleMesh unitCylinder(int slices) {
  slices = std::max(slices, 3);
  TriangleMesh mesh;
  for (int i = 0; i < slices; ++i) {
    const double a0 = 2 * SimTK::Pi * i / slices, a1 = 2 * SimTK::Pi * (i + 1) / slices;
    const SimTK::Vec3 p[4] = {aroundY(1, 1, a0), aroundY(1, -1, a0), aroundY(1, -1, a1), aroundY(1, 1, a1)};
    const SimTK::Vec3 n[4] = {aroundY(1, 0, a0), aroundY(1, 0, a0), aroundY(1, 0, a1), aroundY(1, 0, a1)};
    addSmoothQuad(mesh, p, n);
  }
  addDisc(mesh, 1, true, slices);
  addDisc(mesh, -1, false, slices);
  return mesh;
}

TriangleMesh unitCone(int slices) {
  slices = std::max(slices, 3);
  TriangleMesh mesh;
  // The side's normal tilts up by the half-angle of the cone (45° for radius 1, height 1).
  const double tilt = std::sqrt(0.5);
  for (int i = 0; i < slices; ++i) {
    const double a0 = 2 * SimTK::Pi * i / slices, a1 = 2 * SimTK::Pi * (i + 1) / slices;
    const double aMid = (a0 + a1) / 2;
    mesh.addVertex(SimTK::Vec3(0, 1, 0), aroundY(tilt, tilt, aMid));
    mesh.addVertex(aroundY(1, 0, a0), aroundY(tilt, tilt, a0));
    mesh.addVertex(aroundY(1, 0, a1), aroundY(tilt, tilt, a1));
  }
  addDisc(mesh, 0, false, slices);
  return mesh;
}

TriangleMesh unitCube() {
  TriangleMesh mesh;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      // Face normal n along `axis`; u, v span the face with u x v = n.
      SimTK::Vec3 n(0), u(0), v(0);
      n[axis] = sign;
      u[(axis + 1) % 3] = 1;
      v[(axis + 2) % 3] = 1;
      if (sign < 0) std::swap(u, v);
      const SimTK::Vec3 p[4] = {n - u - v, n + u - v, n + u + v, n - u + v};
      const SimTK::Vec3 normals[4] = {n, n, n, n};
      addSmoothQuad(mesh, p, normals);
    }
  }
  return mesh;
}

TriangleMesh torus(double torusRadius, double tubeRadius, int slices) {
  slices = std::max(slices, 3);
  const int tubeSlices = std::max(slices / 2, 3);
  TriangleMesh mesh;
  auto point = [&](double around, double tube, double r) {
    const SimTK::Vec3 radial(std::cos(around), std::sin(around), 0);
    return (torusRadius + r * std::cos(tube)) * radial + SimTK::Vec3(0, 0, r * std::sin(tube));
  };
  for (int i = 0; i < slices; ++i) {
    const double a0 = 2 * SimTK::Pi * i / slices, a1 = 2 * SimTK::Pi * (i + 1) / slices;
    for (int j = 0; j < tubeSlices; ++j) {
      const double t0 = 2 * SimTK::Pi * j / tubeSlices, t1 = 2 * SimTK::Pi * (j + 1) / tubeSlices;
      const SimTK::Vec3 p[4] = {point(a0, t0, tubeRadius), point(a1, t0, tubeRadius), point(a1, t1, tubeRadius),
                                point(a0, t1, tubeRadius)};
      // The normal is the direction from the tube's centre line, i.e. the point of a unit tube.
      const SimTK::Vec3 n[4] = {point(a0, t0, 1) - point(a0, t0, 0), point(a1, t0, 1) - point(a1, t0, 0),
                                point(a1, t1, 1) - point(a1, t1, 0), point(a0, t1, 1) - point(a0, t1, 0)};
      addSmoothQuad(mesh, p, n);
    }
  }
  return mesh;
}

TriangleMesh fromPolygonalMesh(const SimTK::PolygonalMesh& source) {
  TriangleMesh mesh;
  for (int f = 0; f < source.getNumFaces(); ++f) {
    const int corners = source.getNumVerticesForFace(f);
    const SimTK::Vec3 first = source.getVertexPosition(source.getFaceVertex(f, 0));
    for (int k = 1; k + 1 < corners; ++k)
      mesh.addFlatTriangle(first, source.getVertexPosition(source.getFaceVertex(f, k)),
                           source.getVertexPosition(source.getFaceVertex(f, k + 1)));
  }
  return mesh;
}

}  // namespace ridersim::render

// The drawn ground surface against the height functions it samples (render/ground_surface.h): flat,
// smooth and curved ground within the sampling tolerance, sharp edges across the axes and at 45°
// located to the edge width with vertical faces, zones in their own colour, and pictures in which a
// kerb shows.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render/ground_surface.h"
#include "render/renderer.h"
#include "test_scene.h"

namespace ridersim::render {
namespace {

/// A camera 3.6 m from a target 0.6 m above (x, 0, 0), looking from the side (+z), as the snapshots do.
CameraSpec sideCamera(double x) { return cameraForView("side", SimTK::Vec3(x, 0.6, 0), ViewOptions{3.6}); }

SurfaceField fieldOf(std::function<double(double, double)> h) { return SurfaceField{std::move(h), nullptr}; }

TEST(GroundSurface, FlatFieldIsTheLevelGridOfTwoTrianglesPerCellWithNoEdges) {
  const RenderStyle style;
  const GroundSurface s = buildGroundSurface(fieldOf([](double, double) { return 0.0; }), sideCamera(0), style);
  const int cells = static_cast<int>(std::ceil(groundReach(style, sideCamera(0)) / style.gridSpacing));
  EXPECT_EQ(s.triangleCount(), 2 * (2 * cells) * (2 * cells));
  EXPECT_EQ(s.edgeCells, 0);
  EXPECT_TRUE(s.edgeLines.empty());
  for (std::size_t k = 1; k < s.positions.size(); k += 3) ASSERT_EQ(s.positions[k], 0.0f);
  // Every vertex carries the ground colour exactly: a level face keeps its colour.
  for (std::size_t k = 0; k < s.colors.size(); k += 3) ASSERT_FLOAT_EQ(s.colors[k], float(style.groundColor[0]));
  EXPECT_EQ(drawnHeightAt(s, 1.234, -0.77).value(), 0.0);
}

TEST(GroundSurface, VerticalCurveOfAGradeChangeIsWithinTheSamplingTolerance) {
  // A grade rising from 0 to 10 % between x = 1 and 3 m (H'' = 0.05 /m), then 10 %, with a 4 % cross slope.
  const auto H = [](double x) {
    if (x <= 1) return 0.0;
    if (x <= 3) return 0.025 * (x - 1) * (x - 1);
    return 0.1 + 0.1 * (x - 3);
  };
  const SurfaceField field = fieldOf([&](double x, double z) { return H(x) + 0.04 * z; });
  const SurfaceSampling sampling;
  const GroundSurface s = buildGroundSurface(field, sideCamera(2), RenderStyle{}, sampling);
  EXPECT_EQ(s.edgeCells, 0);
  double worst = 0;
  for (double x = -1; x <= 6; x += 0.0137)
    for (double z : {-0.3, 0.0, 0.26, 0.9}) worst = std::max(worst, std::abs(*drawnHeightAt(s, x, z) - field.height(x, z)));
  // A cell's interpolation error is below the tolerance at its midpoints; inside, at most twice that.
  EXPECT_LT(worst, 2 * sampling.tolerance);
  // The shadow plane under the target is the surface's tangent plane there: slope 0.05 at x = 2.
  EXPECT_NEAR(-s.shadowNormal[0] / s.shadowNormal[1], 0.05, 1e-6);
  EXPECT_NEAR(-s.shadowNormal[2] / s.shadowNormal[1], 0.04, 1e-6);
}

TEST(GroundSurface, KerbAcrossThePathHasAVerticalFaceAtItsEdge) {
  const double edge = 4.0, height = 0.03;  // [m], on a grid line, the worst case for a sampler
  const SurfaceField field = fieldOf([&](double x, double) { return x >= edge ? height : 0.0; });
  const SurfaceSampling sampling;
  const GroundSurface s = buildGroundSurface(field, sideCamera(3.5), RenderStyle{}, sampling);
  EXPECT_GT(s.edgeCells, 0);
  for (double z : {-1.0, -0.26, 0.0, 0.26, 2.0}) {
    EXPECT_NEAR(*drawnHeightAt(s, edge - 2 * sampling.edgeWidth, z), 0.0, 1e-6) << z;
    EXPECT_NEAR(*drawnHeightAt(s, edge + 2 * sampling.edgeWidth, z), height, 1e-6) << z;
  }
  // The outlines lie on the edge, at the kerb's foot and top.
  ASSERT_FALSE(s.edgeLines.empty());
  for (const SimTK::Vec3& p : s.edgeLines) {
    EXPECT_NEAR(p[0], edge, sampling.edgeWidth);
    const double lift = 3 * sampling.lineLift;
    EXPECT_TRUE(std::abs(p[1] - lift) < 1e-6 || std::abs(p[1] - height - lift) < 1e-6) << p[1];
  }
}

TEST(GroundSurface, KerbAt45DegreesIsCutAlongItsEdgeWithoutNewCode) {
  // The edge x + z = 4: at 45° to the path, crossing the cells diagonally.
  const double height = 0.06;
  const SurfaceField field = fieldOf([&](double x, double z) { return x + z >= 4 ? height : 0.0; });
  const SurfaceSampling sampling;
  const GroundSurface s = buildGroundSurface(field, sideCamera(4), RenderStyle{}, sampling);
  EXPECT_GT(s.edgeCells, 0);
  // 2 mm on either side of the edge, anywhere along it: the level of that side.
  const double off = 2e-3 / std::sqrt(2.0);
  for (double z = -1.5; z <= 1.5; z += 0.0731) {
    EXPECT_NEAR(*drawnHeightAt(s, 4 - z - off, z - off), 0.0, 1e-6) << z;
    EXPECT_NEAR(*drawnHeightAt(s, 4 - z + off, z + off), height, 1e-6) << z;
  }
}

TEST(GroundSurface, FrictionZoneIsDrawnInItsColour) {
  RenderStyle style;
  SurfaceField field = fieldOf([](double, double) { return 0.0; });
  field.zone = [](double x, double z) { return x >= 1 && x <= 2.3 && z >= 0 ? 0 : -1; };
  const GroundSurface s = buildGroundSurface(field, sideCamera(1.5), style);
  // The colour of the triangle holding each point.
  const auto colourAt = [&](double x, double z) {
    for (std::size_t t = 0; t + 9 <= s.positions.size(); t += 9) {
      const double ax = s.positions[t], az = s.positions[t + 2], bx = s.positions[t + 3], bz = s.positions[t + 5],
                   cx = s.positions[t + 6], cz = s.positions[t + 8];
      const double d = (bx - ax) * (cz - az) - (cx - ax) * (bz - az);
      const double u = ((x - ax) * (cz - az) - (cx - ax) * (z - az)) / d, v = ((bx - ax) * (z - az) - (x - ax) * (bz - az)) / d;
      if (u >= 0 && v >= 0 && u + v <= 1) return SimTK::Vec3(s.colors[t], s.colors[t + 1], s.colors[t + 2]);
    }
    return SimTK::Vec3(-1);
  };
  const SimTK::Vec3 zone = style.zoneColors[0], ground = style.groundColor;
  EXPECT_NEAR((colourAt(1.5, 0.4) - zone).norm(), 0, 1e-6);
  EXPECT_NEAR((colourAt(2.299, 0.001) - zone).norm(), 0, 1e-6);   // its boundaries to within a millimetre
  EXPECT_NEAR((colourAt(2.301, 0.4) - ground).norm(), 0, 1e-6);
  EXPECT_NEAR((colourAt(1.5, -0.001) - ground).norm(), 0, 1e-6);
  EXPECT_EQ(s.edgeCells, 0);  // a zone is a colour, not a height
}

TEST(GroundSurface, KerbShowsInThePictureAsItsOutlineAcrossThePath) {
  test::TestScene scene;
  Renderer renderer(480, 270, 1);
  const CameraSpec camera = cameraForView("three-quarter", SimTK::Vec3(2.6, 0.6, 0), ViewOptions{3.6});
  const SurfaceField kerb = fieldOf([](double x, double) { return x >= 4 ? 0.03 : 0.0; });
  const SurfaceField level = fieldOf([](double, double) { return 0.0; });
  const Image withKerb = renderer.render(scene.system, scene.state, camera, RenderStyle{}, &kerb);
  const Image without = renderer.render(scene.system, scene.state, camera, RenderStyle{}, &level);
  // Along the kerb's top edge, where it is projected, the picture darkens to the outline colour; the
  // level ground there keeps its own.
  int darker = 0, points = 0;
  for (double z = -1.2; z <= 1.2; z += 0.2) {
    const auto p = projectToPixel(camera, 480, 270, SimTK::Vec3(4.0, 0.03, z));
    if (!p || p->x < 0 || p->y < 0 || p->x >= 480 || p->y >= 270) continue;
    ++points;
    const Rgba8 a = withKerb.at(int(p->x), int(p->y)), b = without.at(int(p->x), int(p->y));
    darker += a.g + 20 < b.g;
  }
  ASSERT_GE(points, 8);
  EXPECT_GE(darker, points - 1);
}

TEST(GroundSurface, SurfaceSharedWithinASquareDrawsTheSameBytesAsOneBuiltForTheCamera) {
  test::TestScene scene;
  Renderer renderer(320, 180, 1);
  const SurfaceField kerb = fieldOf([](double x, double z) { return 0.05 * x + (x - 0.3 * z >= 1 ? 0.03 : 0.0); });
  const RenderStyle style;
  const CameraSpec first = sideCamera(0.9), second = sideCamera(1.1);  // both nearest the grid line x = 1
  ASSERT_TRUE(surfaceSquare(first, style) == surfaceSquare(second, style));
  GroundSurface shared = buildGroundSurface(kerb, first, style);
  setShadowPlane(kerb, second.target[0], second.target[2], shared);
  const Image fromShared = renderer.render(scene.system, scene.state, second, style, shared);
  const Image fresh = renderer.render(scene.system, scene.state, second, style, &kerb);
  EXPECT_TRUE(fromShared.bytes() == fresh.bytes());
  EXPECT_FALSE(surfaceSquare(first, style) == surfaceSquare(sideCamera(1.3), style));
}

}  // namespace
}  // namespace ridersim::render

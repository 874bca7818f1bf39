// Camera math: view and projection matrices, projection to pixels, the named views.

#include <gtest/gtest.h>

#include <cmath>

#include "core/diagnostics.h"
#include "render/camera.h"

namespace ridersim::render {
namespace {

const double kDegree = SimTK::Pi / 180;

SimTK::Vec3 applyPoint(const Matrix4& m, const SimTK::Vec3& p) {
  const SimTK::Vec4 h = m * SimTK::Vec4(p[0], p[1], p[2], 1);
  return {h[0] / h[3], h[1] / h[3], h[2] / h[3]};
}

void expectNear(const SimTK::Vec3& actual, const SimTK::Vec3& expected, double tolerance = 1e-12) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(actual[k], expected[k], tolerance) << "component " << k;
}

TEST(LookAt, PutsTheEyeAtTheOriginAndTheTargetDownMinusZ) {
  const SimTK::Vec3 eye(1, 2, 3), target(1, 2, -2);
  const Matrix4 view = lookAtMatrix(eye, target, SimTK::Vec3(0, 1, 0));
  expectNear(applyPoint(view, eye), SimTK::Vec3(0));
  expectNear(applyPoint(view, target), SimTK::Vec3(0, 0, -5));
  // Looking along -z with y up, Ground +x is to the right and +y up.
  expectNear(applyPoint(view, eye + SimTK::Vec3(1, 0, 0)), SimTK::Vec3(1, 0, 0));
  expectNear(applyPoint(view, eye + SimTK::Vec3(0, 1, 0)), SimTK::Vec3(0, 1, 0));
}

TEST(LookAt, IsARigidMotionForAnObliqueView) {
  const SimTK::Vec3 eye(3, 1.5, -2), target(-0.5, 0.7, 0.4);
  const Matrix4 view = lookAtMatrix(eye, target, SimTK::Vec3(0, 2, 0));  // up need not be unit or orthogonal
  // Distances are preserved, and the target lies on the -z axis at its distance.
  const SimTK::Vec3 a(0.3, -1, 2), b(-1, 0.5, 0.25);
  EXPECT_NEAR((applyPoint(view, a) - applyPoint(view, b)).norm(), (a - b).norm(), 1e-12);
  expectNear(applyPoint(view, target), SimTK::Vec3(0, 0, -(target - eye).norm()));
  // The up direction stays in the upper half of the image plane.
  EXPECT_GT(applyPoint(view, target + SimTK::Vec3(0, 1, 0))[1], 0);
}

TEST(Perspective, MapsTheNearAndFarPlanesAndTheFieldOfView) {
  const double fov = 50 * kDegree, aspect = 1.6, zNear = 0.1, zFar = 40;
  const Matrix4 projection = perspectiveMatrix(fov, aspect, zNear, zFar);
  EXPECT_NEAR(applyPoint(projection, SimTK::Vec3(0, 0, -zNear))[2], -1, 1e-12);
  EXPECT_NEAR(applyPoint(projection, SimTK::Vec3(0, 0, -zFar))[2], 1, 1e-12);
  const double d = 3, halfHeight = d * std::tan(fov / 2);
  EXPECT_NEAR(applyPoint(projection, SimTK::Vec3(0, halfHeight, -d))[1], 1, 1e-12);
  EXPECT_NEAR(applyPoint(projection, SimTK::Vec3(halfHeight * aspect, 0, -d))[0], 1, 1e-12);
}

TEST(ProjectToPixel, PutsTheTargetAtTheCentreAndTheFieldEdgesAtTheImageEdges) {
  CameraSpec camera;
  camera.eye = {0, 1, 5};
  camera.target = {0, 1, 0};
  camera.verticalFieldOfView = 40 * kDegree;
  const int width = 640, height = 400;
  const auto centre = projectToPixel(camera, width, height, camera.target);
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x, 320, 1e-9);
  EXPECT_NEAR(centre->y, 200, 1e-9);
  EXPECT_NEAR(centre->depth, 5, 1e-12);
  const double halfHeight = 5 * std::tan(20 * kDegree);
  const auto top = projectToPixel(camera, width, height, camera.target + SimTK::Vec3(0, halfHeight, 0));
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->y, 0, 1e-9);
  // Seen from +z, Ground +x is to the right; the right edge is aspect times as far as the top.
  const auto right = projectToPixel(camera, width, height, camera.target + SimTK::Vec3(halfHeight * 1.6, 0, 0));
  ASSERT_TRUE(right);
  EXPECT_NEAR(right->x, width, 1e-9);
  EXPECT_NEAR(right->y, 200, 1e-9);
}

TEST(ProjectToPixel, RejectsPointsBehindTheEyeOrBeyondTheClippingRange) {
  CameraSpec camera;
  camera.eye = {0, 0, 5};
  camera.target = {0, 0, 0};
  camera.farDistance = 50;
  EXPECT_FALSE(projectToPixel(camera, 100, 100, SimTK::Vec3(0, 0, 6)));
  EXPECT_FALSE(projectToPixel(camera, 100, 100, SimTK::Vec3(0, 0, 5 - 0.01)));  // nearer than near
  EXPECT_FALSE(projectToPixel(camera, 100, 100, SimTK::Vec3(0, 0, -60)));
  EXPECT_TRUE(projectToPixel(camera, 100, 100, SimTK::Vec3(0, 0, -40)));
}

TEST(ValidateCamera, RejectsCamerasThatCannotFormAnImage) {
  CameraSpec camera;
  EXPECT_NO_THROW(validateCamera(camera));
  CameraSpec same = camera;
  same.eye = same.target;
  EXPECT_THROW(validateCamera(same), InputError);
  CameraSpec parallelUp = camera;
  parallelUp.up = camera.target - camera.eye;
  EXPECT_THROW(validateCamera(parallelUp), InputError);
  CameraSpec flat = camera;
  flat.verticalFieldOfView = 0;
  EXPECT_THROW(validateCamera(flat), InputError);
  CameraSpec inverted = camera;
  inverted.nearDistance = 10;
  inverted.farDistance = 1;
  EXPECT_THROW(validateCamera(inverted), InputError);
}

// Where a point offset from the target lands relative to the image centre, in pixels (y down).
SimTK::Vec2 offsetInImage(const CameraSpec& camera, const SimTK::Vec3& offset) {
  const auto p = projectToPixel(camera, 800, 600, camera.target + offset);
  EXPECT_TRUE(p);
  return p ? SimTK::Vec2(p->x - 400, p->y - 300) : SimTK::Vec2(0);
}

TEST(NamedViews, SitAtTheRequestedDistanceAndLookAtTheTarget) {
  const SimTK::Vec3 target(2, 0.9, -1);
  ViewOptions options;
  options.distance = 3.5;
  for (const std::string& name : knownViewNames()) {
    const CameraSpec camera = cameraForView(name, target, options);
    EXPECT_NEAR((camera.eye - target).norm(), 3.5, 1e-12) << name;
    EXPECT_NO_THROW(validateCamera(camera)) << name;
    const SimTK::Vec2 centre = offsetInImage(camera, SimTK::Vec3(0));
    EXPECT_NEAR(centre.norm(), 0, 1e-9) << name;
  }
}

TEST(NamedViews, SideViewShowsForwardToTheRightAndUpUp) {
  const CameraSpec side = cameraForView("side", SimTK::Vec3(0, 1, 0));
  EXPECT_GT(side.eye[2], 0);  // from the driver's right
  EXPECT_GT(offsetInImage(side, SimTK::Vec3(0.5, 0, 0))[0], 50);
  EXPECT_LT(offsetInImage(side, SimTK::Vec3(0, 0.5, 0))[1], -50);
}

TEST(NamedViews, FrontViewShowsTheDriversRightOnTheImagesLeft) {
  const CameraSpec front = cameraForView("front", SimTK::Vec3(0, 1, 0));
  EXPECT_GT(front.eye[0], 0);
  EXPECT_LT(offsetInImage(front, SimTK::Vec3(0, 0, 0.5))[0], -50);
}

TEST(NamedViews, TopViewShowsForwardUpAndTheRightToTheRight) {
  const CameraSpec top = cameraForView("top", SimTK::Vec3(0, 1, 0));
  EXPECT_NEAR(top.eye[1], 1 + ViewOptions{}.distance, 1e-12);
  EXPECT_LT(offsetInImage(top, SimTK::Vec3(0.5, 0, 0))[1], -50);
  EXPECT_GT(offsetInImage(top, SimTK::Vec3(0, 0, 0.5))[0], 50);
}

TEST(NamedViews, FollowViewStaysBehindAndRightOfTheHeading) {
  for (double heading : {0.0, 0.7, SimTK::Pi / 2, -2.5}) {
    ViewOptions options;
    options.heading = heading;
    const CameraSpec follow = cameraForView("follow", SimTK::Vec3(0, 1, 0), options);
    const SimTK::Vec3 forward(std::cos(heading), 0, -std::sin(heading));
    const SimTK::Vec3 right(std::sin(heading), 0, std::cos(heading));
    const SimTK::Vec3 fromTarget = follow.eye - follow.target;
    EXPECT_LT(dot(fromTarget, forward), -1) << heading;
    EXPECT_GT(dot(fromTarget, right), 0.5) << heading;
    EXPECT_GT(fromTarget[1], 0.5) << heading;
  }
}

TEST(NamedViews, UnknownNameListsTheKnownOnesAndSuggestsTheClosest) {
  try {
    cameraForView("sid", SimTK::Vec3(0));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("view"), std::string::npos);
    EXPECT_NE(message.find("side, front, three-quarter, top, follow"), std::string::npos) << message;
    EXPECT_NE(message.find("did you mean 'side'"), std::string::npos) << message;
  }
  EXPECT_THROW(cameraForView("side", SimTK::Vec3(0), ViewOptions{0.0}), InputError);
}

TEST(HeadingOf, IsTheYawOfTheBodyXAxis) {
  for (double yaw : {0.0, 0.4, -1.2, 3.0}) {
    const SimTK::Rotation R(yaw, SimTK::YAxis);
    EXPECT_NEAR(headingOf(R), yaw, 1e-12);
    // Pitching the body about its own z axis does not change its heading.
    EXPECT_NEAR(headingOf(R * SimTK::Rotation(0.3, SimTK::ZAxis)), yaw, 1e-12);
  }
  EXPECT_EQ(headingOf(SimTK::Rotation(SimTK::Pi / 2, SimTK::ZAxis)), 0);  // x axis straight up
}

}  // namespace
}  // namespace ridersim::render

// The renderer on known scenes: size, background, where bodies appear and in which colour, how
// decoration transforms, scale factors, opacity and composites are honoured, view and state
// dependence, determinism, and bad input.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/diagnostics.h"
#include "render/png_io.h"
#include "render/renderer.h"
#include "test_scene.h"

// OSMesa (Mesa 22) keeps a few hundred bytes per context that it never frees, even for a context created
// and destroyed at once. Not ours to fix: tell LeakSanitizer (sanitize preset) to ignore it.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }

namespace ridersim::render {
namespace {

constexpr int kWidth = 640, kHeight = 400;

std::uint8_t toByte(double c) { return static_cast<std::uint8_t>(std::lround(c * 255)); }

bool isColor(Rgba8 p, const SimTK::Vec3& c, int tolerance = 1) {
  return std::abs(p.r - toByte(c[0])) <= tolerance && std::abs(p.g - toByte(c[1])) <= tolerance &&
         std::abs(p.b - toByte(c[2])) <= tolerance;
}

std::string describe(Rgba8 p) {
  return "(" + std::to_string(p.r) + ", " + std::to_string(p.g) + ", " + std::to_string(p.b) + ")";
}

// The pixel that `point_G` projects to; fails the test if it is off the image.
Rgba8 pixelAt(const Image& image, const CameraSpec& camera, const SimTK::Vec3& point_G) {
  const auto p = projectToPixel(camera, image.width(), image.height(), point_G);
  EXPECT_TRUE(p) << "point behind the camera";
  if (!p) return {};
  const int x = static_cast<int>(std::floor(p->x)), y = static_cast<int>(std::floor(p->y));
  EXPECT_TRUE(x >= 0 && y >= 0 && x < image.width() && y < image.height()) << "off the image: " << x << ", " << y;
  return image.at(std::clamp(x, 0, image.width() - 1), std::clamp(y, 0, image.height() - 1));
}

// Lit colours vary in brightness; these check which channels dominate.
bool looksRed(Rgba8 p) { return p.r > 80 && p.r > 2 * p.g && p.r > 2 * p.b; }
bool looksBlue(Rgba8 p) { return p.b > 50 && p.b > p.r + 30 && p.b > p.g + 20; }
bool looksGreen(Rgba8 p) { return p.g > 80 && p.g > p.r + 40 && p.g > p.b + 40; }
bool looksYellow(Rgba8 p) { return p.r > 120 && p.g > 90 && p.b < p.g / 2; }
bool looksDark(Rgba8 p) { return p.r < 70 && p.g < 70 && p.b < 70; }

// One renderer for the whole suite: creating the OSMesa context and compiling its first shaders is
// the slow part.
class RenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { renderer_ = new Renderer(kWidth, kHeight); }
  static void TearDownTestSuite() {
    delete renderer_;
    renderer_ = nullptr;
  }
  static Renderer& renderer() { return *renderer_; }

  static RenderStyle noGround() {
    RenderStyle style;
    style.drawGround = false;
    return style;
  }

 private:
  static Renderer* renderer_;
};
Renderer* RenderTest::renderer_ = nullptr;

TEST_F(RenderTest, ImageHasTheRequestedSizeAndTheBackgroundAtItsCorners) {
  test::TestScene scene;
  const RenderStyle style = noGround();
  const Image image = renderer().render(scene.system, scene.state, cameraForView("side", {0, 0.9, 0}), style);
  ASSERT_EQ(image.width(), kWidth);
  ASSERT_EQ(image.height(), kHeight);
  for (auto [x, y] : {std::pair{0, 0}, {kWidth - 1, 0}, {0, kHeight - 1}, {kWidth - 1, kHeight - 1}})
    EXPECT_TRUE(isColor(image.at(x, y), style.background)) << x << ", " << y << ": " << describe(image.at(x, y));
}

TEST_F(RenderTest, GroundFillsTheLowerImageAndTheSkyTheUpper) {
  test::TestScene scene;
  const RenderStyle style;
  const Image image = renderer().render(scene.system, scene.state, cameraForView("side", {0, 0.9, 0}), style);
  EXPECT_TRUE(isColor(image.at(0, 0), style.background));
  EXPECT_TRUE(isColor(image.at(kWidth - 1, 0), style.background));
  // The bottom corners are ground close to the camera: ground colour or a grid line, not sky.
  EXPECT_FALSE(isColor(image.at(0, kHeight - 1), style.background, 4)) << describe(image.at(0, kHeight - 1));
}

TEST_F(RenderTest, DriverAndVehicleAppearWhereTheCameraPutsThemInTheirColours) {
  test::TestScene scene;
  const CameraSpec side = cameraForView("side", {0, 0.9, 0});
  const Image image = renderer().render(scene.system, scene.state, side);
  const Rgba8 head = pixelAt(image, side, scene.headCentre());
  EXPECT_TRUE(looksRed(head)) << describe(head);
  const Rgba8 torso = pixelAt(image, side, scene.torso.getBodyOriginLocation(scene.state));
  EXPECT_TRUE(looksBlue(torso)) << describe(torso);
  // The right wheel's tyre, below its hub on the face toward the camera.
  const Rgba8 tyre = pixelAt(image, side, scene.rightWheelCentre() + SimTK::Vec3(0, -0.18, 0.046));
  EXPECT_TRUE(looksDark(tyre)) << describe(tyre);

  // From above, the platform shows beside the driver's feet.
  const CameraSpec top = cameraForView("top", {0, 0.9, 0});
  const Image fromAbove = renderer().render(scene.system, scene.state, top);
  const Rgba8 platform = pixelAt(fromAbove, top, SimTK::Vec3(0.18, test::TestScene::kWheelRadius + 0.1, 0.15));
  EXPECT_TRUE(looksGreen(platform)) << describe(platform);
  const Rgba8 headFromAbove = pixelAt(fromAbove, top, scene.headCentre());
  EXPECT_TRUE(looksRed(headFromAbove)) << describe(headFromAbove);
}

TEST_F(RenderTest, WheelRotationMovesTheSpoke) {
  test::TestScene scene;
  ViewOptions close;
  close.distance = 1.5;
  const SimTK::Vec3 hub = scene.rightWheelCentre();
  const CameraSpec camera = cameraForView("side", hub, close);
  const SimTK::Vec3 above = hub + SimTK::Vec3(0, 0.15, 0.057), below = hub + SimTK::Vec3(0, -0.15, 0.057);
  const Image before = renderer().render(scene.system, scene.state, camera);
  EXPECT_TRUE(looksYellow(pixelAt(before, camera, above))) << describe(pixelAt(before, camera, above));
  EXPECT_FALSE(looksYellow(pixelAt(before, camera, below)));

  scene.rightWheel.setOneQ(scene.state, 0, SimTK::Pi);
  const Image after = renderer().render(scene.system, scene.state, camera);
  EXPECT_FALSE(looksYellow(pixelAt(after, camera, above))) << describe(pixelAt(after, camera, above));
  EXPECT_TRUE(looksYellow(pixelAt(after, camera, below))) << describe(pixelAt(after, camera, below));
}

TEST_F(RenderTest, ViewsGiveDifferentImagesAndTheSameStateTheSameBytes) {
  test::TestScene scene;
  const SimTK::Vec3 target(0, 0.9, 0);
  std::vector<Image> images;
  for (const std::string& name : knownViewNames())
    images.push_back(renderer().render(scene.system, scene.state, cameraForView(name, target)));
  for (std::size_t i = 0; i < images.size(); ++i)
    for (std::size_t j = i + 1; j < images.size(); ++j)
      EXPECT_FALSE(images[i] == images[j]) << knownViewNames()[i] << " vs " << knownViewNames()[j];

  const Image again = renderer().render(scene.system, scene.state, cameraForView("side", target));
  EXPECT_TRUE(again == images[0]);
  // A second renderer (a fresh OSMesa context) gives the same bytes too.
  Renderer other(kWidth, kHeight);
  EXPECT_TRUE(other.render(scene.system, scene.state, cameraForView("side", target)) == images[0]);
}

// A single free body carrying test decorations, seen from the side without ground.
struct DecoratedBody {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::MobilizedBody::Free body;
  SimTK::State state;

  explicit DecoratedBody(const std::vector<std::pair<SimTK::Transform, SimTK::DecorativeGeometry>>& decorations,
                         const SimTK::Transform& X_GB = SimTK::Transform()) {
    matter.setShowDefaultGeometry(false);
    SimTK::Body::Rigid rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::UnitInertia(1)));
    for (const auto& [X_BD, geometry] : decorations) rigid.addDecoration(X_BD, geometry);
    body = SimTK::MobilizedBody::Free(matter.Ground(), SimTK::Transform(), rigid, SimTK::Transform());
    state = system.realizeTopology();
    body.setQToFitTransform(state, X_GB);
    system.realize(state, SimTK::Stage::Position);
  }
};

CameraSpec sideCamera(const SimTK::Vec3& target, double distance = 2) {
  ViewOptions options;
  options.distance = distance;
  return cameraForView("side", target, options);
}

TEST_F(RenderTest, HonoursBodyTransformGeometryTransformAndScaleFactors) {
  // Body turned 90° about z and moved: its x axis points up. The brick sits 0.3 m along body x and is
  // stretched twice along its own x, so it spans Ground y = 1.3 ± 0.2 and x = 0.5 ± 0.05.
  const SimTK::Vec3 green(0.1, 0.85, 0.1);
  SimTK::DecorativeBrick brick(SimTK::Vec3(0.1, 0.05, 0.05));
  brick.setColor(green).setScaleFactors(SimTK::Vec3(2, 1, 1));
  const SimTK::Transform X_GB(SimTK::Rotation(SimTK::Pi / 2, SimTK::ZAxis), SimTK::Vec3(0.5, 1, 0));
  DecoratedBody scene({{SimTK::Transform(SimTK::Vec3(0.3, 0, 0)), brick}}, X_GB);
  const SimTK::Vec3 centre(0.5, 1.3, 0.05);  // on the face toward the camera
  const CameraSpec camera = sideCamera(centre);
  const RenderStyle style = noGround();
  const Image image = renderer().render(scene.system, scene.state, camera, style);
  EXPECT_TRUE(looksGreen(pixelAt(image, camera, centre)));
  EXPECT_TRUE(looksGreen(pixelAt(image, camera, centre + SimTK::Vec3(0, 0.17, 0))));
  EXPECT_TRUE(looksGreen(pixelAt(image, camera, centre + SimTK::Vec3(0, -0.17, 0))));
  EXPECT_TRUE(isColor(pixelAt(image, camera, centre + SimTK::Vec3(0, 0.25, 0)), style.background));
  EXPECT_TRUE(isColor(pixelAt(image, camera, centre + SimTK::Vec3(0.09, 0, 0)), style.background));
}

TEST_F(RenderTest, CompositeDecorationsPlaceTheirParts) {
  SimTK::Decorations group;
  group.addDecoration(SimTK::Transform(SimTK::Vec3(0, 0.4, 0)),
                      SimTK::DecorativeSphere(0.08).setColor(SimTK::Vec3(0.9, 0.1, 0.1)));
  group.addDecoration(SimTK::Transform(SimTK::Vec3(0, -0.4, 0)),
                      SimTK::DecorativeSphere(0.08).setColor(SimTK::Vec3(0.1, 0.2, 0.9)));
  // The whole group is lifted by its own transform as well.
  group.setTransform(SimTK::Transform(SimTK::Vec3(0, 1, 0)));
  DecoratedBody scene({{SimTK::Transform(), group}});
  const CameraSpec camera = sideCamera({0, 1, 0});
  const Image image = renderer().render(scene.system, scene.state, camera, noGround());
  EXPECT_TRUE(looksRed(pixelAt(image, camera, {0, 1.4, 0.07})));
  EXPECT_TRUE(looksBlue(pixelAt(image, camera, {0, 0.6, 0.07})));
  EXPECT_TRUE(isColor(pixelAt(image, camera, {0, 1, 0}), noGround().background));
}

TEST_F(RenderTest, TranslucentGeometryShowsWhatIsBehindIt) {
  const SimTK::Vec3 red(0.9, 0.1, 0.1), blue(0.1, 0.2, 0.9);
  auto sceneWithSphereOpacity = [&](double opacity) {
    return DecoratedBody({{SimTK::Transform(SimTK::Vec3(0, 1, -0.3)), SimTK::DecorativeBrick(SimTK::Vec3(0.2)).setColor(red)},
                          {SimTK::Transform(SimTK::Vec3(0, 1, 0.2)),
                           SimTK::DecorativeSphere(0.1).setColor(blue).setOpacity(opacity)}});
  };
  const CameraSpec camera = sideCamera({0, 1, 0});
  DecoratedBody opaque = sceneWithSphereOpacity(1);
  DecoratedBody translucent = sceneWithSphereOpacity(0.5);
  const Rgba8 solid = pixelAt(renderer().render(opaque.system, opaque.state, camera, noGround()), camera, {0, 1, 0.3});
  const Rgba8 mixed =
      pixelAt(renderer().render(translucent.system, translucent.state, camera, noGround()), camera, {0, 1, 0.3});
  EXPECT_TRUE(looksBlue(solid)) << describe(solid);
  // Half the brick's red shows through the half-transparent blue sphere.
  EXPECT_GT(mixed.r, solid.r + 30) << describe(mixed) << " vs " << describe(solid);
  EXPECT_GT(mixed.b, 60) << describe(mixed);
}

TEST_F(RenderTest, DrawsLinesDefaultColouredAndHiddenGeometryCorrectly) {
  const SimTK::Vec3 yellow(1, 0.85, 0);
  SimTK::DecorativeSphere hidden(0.1);
  hidden.setColor(SimTK::Vec3(0.9, 0.1, 0.1)).setRepresentation(SimTK::DecorativeGeometry::Hide);
  DecoratedBody scene({{SimTK::Transform(), SimTK::DecorativeLine(SimTK::Vec3(-0.5, 1.3, 0), SimTK::Vec3(0.5, 1.3, 0))
                                               .setColor(yellow)
                                               .setLineThickness(4)},
                       {SimTK::Transform(SimTK::Vec3(0, 0.8, 0)), SimTK::DecorativeSphere(0.1)},
                       {SimTK::Transform(SimTK::Vec3(0.4, 0.8, 0)), hidden}});
  const CameraSpec camera = sideCamera({0, 1, 0});
  const RenderStyle style = noGround();
  const Image image = renderer().render(scene.system, scene.state, camera, style);
  // Lines are drawn unlit in their own colour.
  EXPECT_TRUE(isColor(pixelAt(image, camera, {0.2, 1.3, 0}), yellow, 3)) << describe(pixelAt(image, camera, {0.2, 1.3, 0}));
  const Rgba8 grey = pixelAt(image, camera, {0, 0.8, 0.1});
  EXPECT_LT(std::abs(grey.r - grey.g), 8);
  EXPECT_LT(std::abs(grey.g - grey.b), 12);
  EXPECT_GT(grey.g, 100) << describe(grey);
  EXPECT_TRUE(isColor(pixelAt(image, camera, {0.4, 0.8, 0.1}), style.background));
}

TEST_F(RenderTest, ShadowsDarkenTheGroundBelowABody) {
  // A brick floating 1 m above the ground, lit from straight above: its shadow is right below it.
  DecoratedBody scene({{SimTK::Transform(SimTK::Vec3(0, 1, 0)), SimTK::DecorativeBrick(SimTK::Vec3(0.3, 0.05, 0.3))}});
  RenderStyle style;
  style.lightDirection = {0, 1, 0};
  ViewOptions options;
  options.distance = 4;
  const CameraSpec camera = cameraForView("three-quarter", {0, 0.2, 0}, options);
  const Image lit = renderer().render(scene.system, scene.state, camera, style);
  style.shadows = false;
  const Image unshadowed = renderer().render(scene.system, scene.state, camera, style);
  // Between grid lines, 0.2 m off the centre.
  const SimTK::Vec3 underBrick(0.2, 0, 0.2);
  const Rgba8 shaded = pixelAt(lit, camera, underBrick), plain = pixelAt(unshadowed, camera, underBrick);
  EXPECT_LT(shaded.g + 30, plain.g) << describe(shaded) << " vs " << describe(plain);
  // Away from the brick the ground is untouched.
  EXPECT_EQ(pixelAt(lit, camera, {1.2, 0, 1.2}), pixelAt(unshadowed, camera, {1.2, 0, 1.2}));
}

TEST_F(RenderTest, DrawsEveryKindOfDecorativeGeometryAtItsPlace) {
  using SimTK::Vec3;
  const Vec3 orange(0.95, 0.45, 0.05);
  const std::vector<std::pair<std::string, SimTK::DecorativeGeometry>> kinds = {
      {"point", SimTK::DecorativePoint(Vec3(0)).setLineThickness(6)},
      {"circle", SimTK::DecorativeCircle(0.15)},
      {"frame", SimTK::DecorativeFrame(0.3).setLineThickness(4)},
      {"arrow", SimTK::DecorativeArrow(Vec3(-0.2, 0, 0), Vec3(0.25, 0, 0), 0.12).setLineThickness(4)},
      {"cone", SimTK::DecorativeCone(Vec3(0, -0.1, 0), SimTK::UnitVec3(0, 1, 0), 0.3, 0.12)},
      {"torus", SimTK::DecorativeTorus(0.15, 0.04)},
      {"mesh", SimTK::DecorativeMesh(SimTK::PolygonalMesh::createSphereMesh(0.15, 2))},
      {"wireframe ellipsoid", SimTK::DecorativeEllipsoid(Vec3(0.2, 0.1, 0.1)).setRepresentation(
                                  SimTK::DecorativeGeometry::DrawWireframe)}};
  const RenderStyle style = noGround();
  for (const auto& [name, shape] : kinds) {
    SimTK::DecorativeGeometry coloured = shape;
    if (name != "frame") coloured.setColor(orange);
    DecoratedBody scene({{SimTK::Transform(Vec3(0, 1, 0)), coloured}});
    const CameraSpec camera = sideCamera({0, 1, 0}, 1.2);
    const Image image = renderer().render(scene.system, scene.state, camera, style);
    int drawn = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) drawn += !isColor(image.at(x, y), style.background, 2);
    EXPECT_GT(drawn, 20) << name;
    // Everything is centred on the body origin and stays well inside the middle of the image.
    for (auto [x, y] : {std::pair{40, 40}, {kWidth - 40, kHeight - 40}})
      EXPECT_TRUE(isColor(image.at(x, y), style.background)) << name;
  }
}

TEST(RendererInput, RejectsZeroHugeAndBadlySupersampledSizes) {
  EXPECT_THROW(Renderer(0, 100), InputError);
  EXPECT_THROW(Renderer(100, 0), InputError);
  EXPECT_THROW(Renderer(-5, 100), InputError);
  EXPECT_THROW(Renderer(Renderer::kMaxSize + 1, 100), InputError);
  EXPECT_THROW(Renderer(100, 100, 0), InputError);
  EXPECT_THROW(Renderer(100, 100, Renderer::kMaxSupersampling + 1), InputError);
  try {
    Renderer(0, 720);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("resolution"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0x720"), std::string::npos) << e.what();
  }
}

TEST_F(RenderTest, RejectsAnUnusableCameraOrStyle) {
  test::TestScene scene;
  CameraSpec degenerate;
  degenerate.eye = degenerate.target;
  EXPECT_THROW(renderer().render(scene.system, scene.state, degenerate), InputError);
  RenderStyle badColour;
  badColour.background = {1.5, 0, 0};
  EXPECT_THROW(renderer().render(scene.system, scene.state, CameraSpec{}, badColour), InputError);
  RenderStyle badGrid;
  badGrid.gridSpacing = 0;
  EXPECT_THROW(renderer().render(scene.system, scene.state, CameraSpec{}, badGrid), InputError);
}

}  // namespace
}  // namespace ridersim::render

// The wheels' decoration shows their rotation: a light spoke on the black tyre, seen in rendered
// pictures to turn with the wheel's joint angle (positive = forward rolling, clockwise in the side view).

#include <gtest/gtest.h>

#include <cmath>

#include "core/paths.h"
#include "model/rig.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "vehicle/vehicle_loader.h"

namespace ridersim {
namespace {

constexpr int kSize = 160;  // [px], square pictures

/// The light pixels inside the projected disc of the right wheel, seen from the side.
struct Marking {
  int count = 0;
  double angle = 0;     ///< direction of their centroid from the wheel centre in the picture, from
                        ///< "up", positive clockwise [rad]
  double distance = 0;  ///< centroid's distance from the wheel centre, in wheel radii
  double pixelRadius = 0;  ///< the wheel's radius in the picture [px]
  std::vector<bool> mask;
};

// With rotor bodies on a gear constraint, and with the reduced drivetrain, whose wheel body turns
// s times as far as the wheel (its spoke is drawn at the true angle).
class WheelDecoration : public ::testing::TestWithParam<vehicle::GearConstraint> {
 protected:
  WheelDecoration() : rig_(vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml")).spec, vehicleOnly(GetParam())) {
    state_ = rig_.restingState();
  }

  static model::RigOptions vehicleOnly(vehicle::GearConstraint gear) {
    model::RigOptions o;
    o.lumpedDriver = false;
    o.vehicle.gear = gear;
    return o;
  }

  /// The marking with the wheel turned `wheelAngle` [rad] relative to the chassis.
  Marking markingAt(double wheelAngle) {
    const SimTK::MobilizedBody& wheel = rig_.vehicle().wheel(Side::Right);
    wheel.setOneQ(state_, 0, rig_.vehicle().wheelSpinScale() * wheelAngle);
    rig_.system().realize(state_, SimTK::Stage::Position);
    const SimTK::Vec3 centre = wheel.getBodyOriginLocation(state_);
    render::ViewOptions view;
    view.distance = 1.2;
    const render::CameraSpec camera = render::cameraForView("side", centre, view);
    const auto c = render::projectToPixel(camera, kSize, kSize, centre);
    const double radius = rig_.vehicle().spec().wheel.radius;
    const auto top = render::projectToPixel(camera, kSize, kSize, centre + SimTK::Vec3(0, radius, 0));
    const double pixelRadius = std::hypot(top->x - c->x, top->y - c->y);
    const render::Image image = renderer_.render(rig_.system(), state_, camera);

    Marking m;
    m.pixelRadius = pixelRadius;
    m.mask.assign(kSize * kSize, false);
    double sx = 0, sy = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const double dx = x + 0.5 - c->x, dy = y + 0.5 - c->y;
        const render::Rgba8 p = image.at(x, y);
        const bool light = p.r > 150 && p.g > 150 && p.b > 150;
        if (std::hypot(dx, dy) > 0.9 * pixelRadius || !light) continue;
        m.mask[y * kSize + x] = true;
        ++m.count;
        sx += dx;
        sy += dy;
      }
    if (m.count == 0) return m;
    sx /= m.count;
    sy /= m.count;
    m.angle = std::atan2(sx, -sy);  // image y points down: "up" is -y, clockwise towards +x
    m.distance = std::hypot(sx, sy) / pixelRadius;
    return m;
  }

  model::Rig rig_;
  SimTK::State state_;
  render::Renderer renderer_{kSize, kSize};
};

TEST_P(WheelDecoration, SpokeTurnsAQuarterTurnWithTheWheel) {
  const Marking upright = markingAt(0);
  const Marking turned = markingAt(SimTK::Pi / 2);
  // The spoke's face is 0.85 x 0.14 wheel radii: about 0.12 R² of light pixels (less what the
  // smoothing of its edges blends into the tyre).
  ASSERT_GT(upright.count, 0) << "no light marking on the wheel";
  const double area = 0.85 * 0.14 * upright.pixelRadius * upright.pixelRadius;
  EXPECT_GT(upright.count, 0.6 * area);
  EXPECT_LT(upright.count, 1.2 * area);
  // At q = 0 it points up (along the wheel's +y, parallel to the chassis'), its centroid halfway out.
  EXPECT_NEAR(upright.angle, 0.0, 0.1);
  EXPECT_NEAR(upright.distance, 0.85 / 2, 0.1);
  // A quarter turn of forward rolling (about -z) turns it clockwise in the side view: it points forward.
  EXPECT_NEAR(turned.angle, SimTK::Pi / 2, 0.1);
  EXPECT_NEAR(turned.distance, 0.85 / 2, 0.1);
  EXPECT_NEAR(turned.count, upright.count, 0.25 * upright.count);  // the same spoke, turned
  // Few of the marked pixels stay marked: the marking moved.
  int both = 0;
  for (int i = 0; i < kSize * kSize; ++i) both += upright.mask[i] && turned.mask[i];
  EXPECT_LT(both, 0.15 * upright.count);
}

INSTANTIATE_TEST_SUITE_P(Drivetrains, WheelDecoration,
                         ::testing::Values(vehicle::GearConstraint::CoordinateCoupler, vehicle::GearConstraint::ReducedInertia));

}  // namespace
}  // namespace ridersim

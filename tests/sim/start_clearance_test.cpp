// The start in front of a kerb (sim/start_clearance.h): the vehicle alone at rest (tests/support/
// vehicle_alone.h) may have a kerb's edge touching its rim, not inside it; the smallest x_m the error
// names is the rim's reach at the kerb's height, sqrt(R² - (y_C - h)²), and a kerb there is taken.

#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "sim/start_clearance.h"
#include "../support/vehicle_alone.h"

namespace ridersim {
namespace {

ground::GroundSpec kerbAt(double x, double height, double angle = 0) {
  ground::GroundSpec g;
  g.sourceFile = "kerb.yaml";
  ground::HeightFeature kerb{ground::HeightFeature::Shape::Step, x, height};
  kerb.angle = angle;
  g.features.push_back(kerb);
  return g;
}

TEST(StartClearance, AKerbMayTouchTheWheelAtRestButNotReachInsideIt) {
  const auto rig = test::vehicleAlone();
  SimTK::State s = rig->restingState(0);
  const double R = rig->vehicle().spec().wheel.radius, h = 0.03;
  const double y = rig->vehicle().wheel(Side::Left).getBodyOriginLocation(s)[1];
  const double reach = std::sqrt(R * R - (y - h) * (y - h));
  EXPECT_GT(reach, std::sqrt(R * R - (R - h) * (R - h)));  // the deflected wheel reaches farther
  EXPECT_NO_THROW(sim::checkWheelsClearOfEdges(*rig, s, kerbAt(reach + 1e-6, h)));
  try {
    sim::checkWheelsClearOfEdges(*rig, s, kerbAt(reach - 0.002, h));
    ADD_FAILURE() << "a kerb 2 mm inside the rim was taken";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    const Diagnostic& d = e.diagnostics().front();
    EXPECT_EQ(d.file, "kerb.yaml");
    EXPECT_EQ(d.key, "features[0].x_m");
    EXPECT_NE(d.message.find("2.0 mm inside"), std::string::npos) << d.message;
    EXPECT_NE(d.message.find(fmt::format("x_m >= {:.3f}", std::ceil(reach * 1e3) / 1e3)), std::string::npos)
        << d.message;
  }
  // A step down or a kerb far ahead is no concern at the start; a kerb at 30° is met first by the left
  // wheel (z < 0), whose plane crosses its edge at x0 - W/2·tan(30°).
  EXPECT_NO_THROW(sim::checkWheelsClearOfEdges(*rig, s, kerbAt(0.05, -0.02)));
  const double halfTrack = std::abs(rig->vehicle().wheel(Side::Left).getBodyOriginLocation(s)[2]);
  const double angle = SimTK::Pi / 6;
  EXPECT_NO_THROW(sim::checkWheelsClearOfEdges(*rig, s, kerbAt(reach + halfTrack * std::tan(angle) + 1e-6, h, angle)));
  EXPECT_THROW(sim::checkWheelsClearOfEdges(*rig, s, kerbAt(reach + halfTrack * std::tan(angle) - 1e-3, h, angle)),
               InputError);
}

}  // namespace
}  // namespace ridersim

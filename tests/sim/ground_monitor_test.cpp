// GroundMonitor on the vehicle alone, moved by hand past a step at x = 2 m and a pothole from 4 m to
// 4.3 m (a bump, smooth, is not watched): with R the wheel radius, a feature is reached once the axle
// is within R of its first edge, passed once it is R beyond its last, and settled after 1 s of both
// wheels loaded and gripping (sim/ground_monitor.cpp). The ground under the wheels stays flat: the
// monitor reads positions and tire loads, and the test sets both.

#include <gtest/gtest.h>

#include <cmath>

#include "sim/ground_monitor.h"
#include "../support/vehicle_alone.h"

namespace ridersim {
namespace {

using test::moveTo;
using test::sampleAt;

ground::GroundSpec stepPotholeAndBump() {
  ground::GroundSpec g;
  using Shape = ground::HeightFeature::Shape;
  g.features.push_back({Shape::Step, 2.0, 0.05});
  g.features.push_back({Shape::Bump, 3.0, 0.02, 0.5});
  g.features.push_back({Shape::Pothole, 4.0, -0.04, 0.3});
  return g;
}

// Guards the reach and pass distances (a wheel radius before the first edge, after the last), that a
// bump is not an encounter, and the loads and airborne time recorded meanwhile.
TEST(GroundMonitor, AFeatureIsReachedAWheelRadiusBeforeItAndPassedARadiusAfter) {
  const auto rig = test::vehicleAlone();
  SimTK::State s = rig->restingState(0);
  const double R = rig->vehicle().spec().wheel.radius, period = 0.01;
  const sim::GroundMonitor monitor(*rig, stepPotholeAndBump(), period);
  const std::vector<sim::FeatureEncounter>& encounters = monitor.encounters();
  ASSERT_EQ(encounters.size(), 2u);
  EXPECT_EQ(encounters[0].feature, 0);
  EXPECT_EQ(encounters[1].feature, 2);
  const double standing = rig->vehicle().tire(Side::Left).load(s);
  ASSERT_GT(standing, 0);

  moveTo(*rig, s, 2.0 - R - 0.001);
  sampleAt(monitor, s, 0.1);
  EXPECT_FALSE(encounters[0].reached);
  moveTo(*rig, s, 2.0 - R + 0.001);
  sampleAt(monitor, s, 0.2);
  EXPECT_TRUE(encounters[0].reached);
  EXPECT_DOUBLE_EQ(encounters[0].reachTime, 0.2);
  EXPECT_NEAR(encounters[0].loadBefore, standing, 1e-9);
  EXPECT_FALSE(encounters[1].reached);

  moveTo(*rig, s, 2.0 + R - 0.001, 0.05);  // thrown up: both wheels off the ground for one sample
  sampleAt(monitor, s, 0.3);
  EXPECT_FALSE(encounters[0].passed);
  EXPECT_DOUBLE_EQ(encounters[0].airborneTime, period);
  moveTo(*rig, s, 2.0 + R + 0.001, -0.05 - 0.002);  // lands 2 mm lower than standing: a larger load
  sampleAt(monitor, s, 0.4);
  EXPECT_TRUE(encounters[0].passed);
  EXPECT_DOUBLE_EQ(encounters[0].passTime, 0.4);
  EXPECT_GT(encounters[0].peakLoad, standing);
  EXPECT_NEAR(encounters[0].peakLoad, rig->vehicle().tire(Side::Left).load(s), 1e-9);

  moveTo(*rig, s, 4.3 + R - 0.001, 0.002);
  sampleAt(monitor, s, 0.5);
  EXPECT_TRUE(encounters[1].reached);  // the pothole's first edge is long behind its reach distance
  EXPECT_FALSE(encounters[1].passed);   // but its last edge is not a radius behind yet
  moveTo(*rig, s, 4.3 + R + 0.001);
  sampleAt(monitor, s, 0.6);
  EXPECT_TRUE(encounters[1].passed);
}

// Guards the settling rule: past the feature, 1 s of both wheels loaded and gripping, restarted by a
// sample in the air; a saturated motor meanwhile is recorded.
TEST(GroundMonitor, SettlesAfterASecondOnTheGroundCountedFromTheLastSampleInTheAir) {
  const auto rig = test::vehicleAlone();
  SimTK::State s = rig->restingState(0);
  const double R = rig->vehicle().spec().wheel.radius;
  const sim::GroundMonitor monitor(*rig, stepPotholeAndBump(), 0.01);
  const sim::FeatureEncounter& step = monitor.encounters()[0];

  moveTo(*rig, s, 2.0 + R + 0.01);  // reached and passed at once
  rig->vehicle().motors().setCommand(s, Side::Left, 1e4);  // far above the peak torque
  sampleAt(monitor, s, 1.0);
  ASSERT_TRUE(step.passed);
  EXPECT_TRUE(step.motorsSaturated);
  rig->vehicle().motors().setCommand(s, Side::Left, 0);
  sampleAt(monitor, s, 1.5);
  moveTo(*rig, s, 2.0 + R + 0.01, 0.05);
  sampleAt(monitor, s, 1.8);  // in the air: the count starts again
  moveTo(*rig, s, 2.0 + R + 0.01, -0.05);
  sampleAt(monitor, s, 2.0);  // gripping since 2.0 s
  sampleAt(monitor, s, 2.9);
  EXPECT_FALSE(step.settled);
  sampleAt(monitor, s, 3.0);
  EXPECT_TRUE(step.settled);
  EXPECT_DOUBLE_EQ(step.settleTime, 3.0);
}

// Guards the reach and pass distances of an edge at an angle and of a ramp: the 45° kerb's edge
// crosses the left wheel's path (z = -W/2) W/2 before x0 and the right one's W/2 after it, and a
// ramped step is passed a radius beyond its top.
TEST(GroundMonitor, AnAngledRampedStepIsReachedAtTheFirstWheelsCrossingAndPassedBeyondItsTopAtTheLast) {
  const auto rig = test::vehicleAlone();
  SimTK::State s = rig->restingState(0);
  const double R = rig->vehicle().spec().wheel.radius, half = rig->vehicle().spec().geometry.trackWidth / 2;
  ground::GroundSpec g;
  ground::HeightFeature step{ground::HeightFeature::Shape::Step, 2.0, 0.03};
  step.angle = SimTK::Pi / 4;
  step.entryRun = 0.03 * std::sqrt(2.0);  // its top 3·sqrt(2) cm across the edges, 6 cm further along x
  g.features.push_back(step);
  const sim::GroundMonitor monitor(*rig, g, 0.01);
  const sim::FeatureEncounter& e = monitor.encounters().at(0);
  moveTo(*rig, s, 2.0 - half - R - 0.001);
  sampleAt(monitor, s, 0.1);
  EXPECT_FALSE(e.reached);
  moveTo(*rig, s, 2.0 - half - R + 0.001);
  sampleAt(monitor, s, 0.2);
  EXPECT_TRUE(e.reached);
  const double top = 2.0 + half + 0.06;  // where the ramp's top crosses the right wheel's path
  moveTo(*rig, s, top + R - 0.001);
  sampleAt(monitor, s, 0.3);
  EXPECT_FALSE(e.passed);
  moveTo(*rig, s, top + R + 0.001);
  sampleAt(monitor, s, 0.4);
  EXPECT_TRUE(e.passed);
}

}  // namespace
}  // namespace ridersim

// The tires on uneven ground (vehicle/tire_force.h with ground/ground_profile.h), against mechanics
// that hold exactly: without dissipation the energy is conserved over grades, a bump and a kerb
// (the contact forces derive from the springs' potential); on a frictionless grade the system's
// momentum along the slope grows at exactly M·g·sin(beta) (only normal forces act besides gravity);
// under the paper's feedback each wheel meets a kerb at 45° where the edge crosses its own plane.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>

#include "ground/ground_profile.h"
#include "paper_feedback.h"
#include "rig_test_support.h"

namespace ridersim {
namespace {

using testing::accurate;
using testing::advance;
using testing::shippedVehicle;

model::RigOptions vehicleAloneOn(const ground::GroundSpec& spec, bool dissipation) {
  model::RigOptions o;
  o.lumpedDriver = false;
  o.vehicle.ground = std::make_shared<const ground::GroundProfile>(spec);
  if (!dissipation) o.vehicle.tireSwitches = vehicle::TireSwitches{false, false, false};
  return o;
}

TEST(GroundContact, EnergyIsConservedOverGradesABumpAKerbAndAPotholeWithoutDissipation) {
  ground::GroundSpec spec;
  spec.grade = {{1.5, 0}, {2.5, 0.05}, {3.5, 0.05}, {4.5, 0}};  // up 10 cm over 3 m, then level
  spec.crossSlope = {{1.5, 0}, {3.5, 0.02}};
  spec.features.push_back({ground::HeightFeature::Shape::Bump, 5.0, 0.02, 0.6});
  spec.features.push_back({ground::HeightFeature::Shape::Step, 6.5, 0.025});
  // Shorter than the wheel's diameter: a wheel in it has both rims in its section at once.
  spec.features.push_back({ground::HeightFeature::Shape::Pothole, 7.5, -0.03, 0.3});
  model::Rig rig(shippedVehicle(), vehicleAloneOn(spec, false));
  const vehicle::VehicleModel& v = rig.vehicle();
  SimTK::State s = rig.restingState(2.5);
  const double e0 = rig.system().calcEnergy(s);
  double drift = 0, climbed = 0, edge = 0;
  advance(rig.system(), s, 4.0, accurate(1e-8), 0.005, [&](const SimTK::State& x) {
    drift = std::max(drift, std::abs(rig.system().calcEnergy(x) - e0) / std::abs(e0));
    climbed = std::max(climbed, v.chassis().getBodyOriginLocation(x)[1]);
    for (Side side : kBothSides)
      for (const vehicle::TireContact& c : v.tire(side).contacts(x)) edge = std::max(edge, c.edge ? c.normalForce : 0.0);
  });
  rig.system().realize(s, SimTK::Stage::Position);
  // It went over all of it (sliding on frictionless tires, slowed by the climb: 2.5 m/s is enough).
  EXPECT_GT(v.chassis().getBodyOriginLocation(s)[0], 8.0);
  EXPECT_GT(climbed, 0.10 + 0.025 + 0.2);  // on the kerb's top, 12.5 cm up
  EXPECT_GT(edge, 100);                    // the kerb's corner carried the wheels for a while
  // Measured 1.9e-4 (5.5e-5 on the bump, the rest as the wheel, dropped into the pothole, climbs out
  // over its far rim, yawed 21° and sliding sideways on the cross slope): on a curved surface the tangent plane at the lowest rim point is conservative to
  // first order only, and so is the enveloping contact's placing of an edge's face in a rolled and
  // yawed wheel plane (tests/vehicle/tire_envelope_test.cpp; before the face was placed along its lean
  // it drifted 1.8e-3 here with the cross slope, and 1.6e-3 more in the pothole before the lean's
  // gradient was kept).
  EXPECT_LT(drift, 3e-4) << drift;
}

/// The largest relative energy error of the vehicle alone, frictionless and undamped, sliding at
/// 2.5 m/s for `duration` over `spec`, and the wheels' smallest x at the end.
struct EnergyRun {
  double drift = 0, reached = 0;
};
EnergyRun slideOver(const ground::GroundSpec& spec, double duration) {
  model::Rig rig(shippedVehicle(), vehicleAloneOn(spec, false));
  const vehicle::VehicleModel& v = rig.vehicle();
  SimTK::State s = rig.restingState(2.5);
  const double e0 = rig.system().calcEnergy(s);
  EnergyRun run;
  advance(rig.system(), s, duration, accurate(1e-8), 0.005, [&](const SimTK::State& x) {
    run.drift = std::max(run.drift, std::abs(rig.system().calcEnergy(x) - e0) / std::abs(e0));
  });
  rig.system().realize(s, SimTK::Stage::Position);
  run.reached = std::min(v.wheel(Side::Left).getBodyOriginLocation(s)[0], v.wheel(Side::Right).getBodyOriginLocation(s)[0]);
  return run;
}

TEST(GroundContact, EnergyIsConservedOverRampsAndAnAngledKerbWithoutDissipation) {
  // A pothole with a 45° entry and a 30° exit, and a 3 cm step with a 30° ramp at -20° to the path:
  // the section's kinks (tire_envelope.h) keep the force the gradient of the springs' energy.
  ground::GroundSpec ramps;
  ground::HeightFeature hole{ground::HeightFeature::Shape::Pothole, 3.0, -0.03, 0.6};
  hole.entryRun = 0.03 / std::tan(SimTK::Pi / 4);
  hole.exitRun = 0.03 / std::tan(SimTK::Pi / 6);
  ground::HeightFeature ramp{ground::HeightFeature::Shape::Step, 5.0, 0.03};
  ramp.angle = -SimTK::Pi / 9;
  ramp.entryRun = 0.03 / std::tan(SimTK::Pi / 6);
  ramps.features = {hole, ramp};
  const EnergyRun overRamps = slideOver(ramps, 2.6);
  EXPECT_GT(overRamps.reached, 5.6);
  // Measured 2.5e-6 (1.8e-8 for the pothole alone, 7.6e-8 for the step alone).
  EXPECT_LT(overRamps.drift, 1e-5) << overRamps.drift;
  // A 2.5 cm kerb at 45°: one wheel at a time, so the vehicle yaws and rolls over it.
  ground::GroundSpec angled;
  ground::HeightFeature kerb{ground::HeightFeature::Shape::Step, 3.0, 0.025};
  kerb.angle = SimTK::Pi / 4;
  angled.features = {kerb};
  const EnergyRun overKerb = slideOver(angled, 2.0);
  EXPECT_GT(overKerb.reached, 3.6);
  // Measured 4.8e-5: the wheel tilted against the surface at the corner (tire_force.h).
  EXPECT_LT(overKerb.drift, 1e-4) << overKerb.drift;
}

TEST(GroundContact, OnAFrictionlessGradeTheMomentumAlongTheSlopeGrowsAtMgSinBeta) {
  ground::GroundSpec spec;
  spec.grade = {{2, 0}, {4, -0.12}};  // a 12 % downhill from 4 m
  model::Rig rig(shippedVehicle(), vehicleAloneOn(spec, false));
  const vehicle::VehicleModel& v = rig.vehicle();
  SimTK::State s = rig.restingState(0);
  // Put the vehicle on the grade at x = 8 m, its wheels at the same distance from the surface as on
  // the level (the perpendicular distance r is the vertical one times cos(beta)).
  const double beta = std::atan(0.12);
  const ground::GroundProfile profile(spec);
  const SimTK::Vec3 start = v.chassis().getBodyOriginLocation(s);
  v.chassis().setQToFitTranslation(s, SimTK::Vec3(8, profile.height(8, 0) + start[1] / std::cos(beta), 0));
  rig.system().realize(s, SimTK::Stage::Velocity);
  const double M = rig.totalMass(s), g = v.spec().gravity;
  const SimTK::Vec3 down(std::cos(beta), -std::sin(beta), 0);  // along the slope, downhill
  const double t = 1.0;
  advance(rig.system(), s, t, accurate(1e-9), t);
  rig.system().realize(s, SimTK::Stage::Velocity);
  const SimTK::Vec3 p = M * rig.matter().calcSystemMassCenterVelocityInGround(s);
  // The normal forces are perpendicular to the slope, so they do not change this momentum.
  EXPECT_NEAR(SimTK::dot(p, down), M * g * std::sin(beta) * t, 1e-4 * M * g * std::sin(beta) * t);
  EXPECT_GT(v.chassis().getBodyOriginLocation(s)[0], 8.4);  // slid downhill, on the grade
}

TEST(GroundContact, UnderThePapersFeedbackEachWheelMeetsA45DegreeKerbWhereItsLineCrossesItsPlane) {
  // 3 cm, its edge x = 1.2 m + z·tan(45°). A wheel meets the corner when the edge's crossing of its
  // plane comes within the reach of its rim at 3 cm, sqrt(R² - (y_C - 3 cm)²) of its centre. Rolling
  // straight at 0.3 m/s from x = 0 the left wheel (z = -W/2) does so at (1.2 - W/2·tan 45° - reach)/v;
  // the right one would follow W·tan(45°)/v = 1.73 s later, but the left wheel's corner slows the
  // vehicle and yaws it (the paper's law is planar: nothing holds the heading), and its jump onto
  // the kerb throws it (issue 25): the right wheel meets the edge where its own plane, yawed, crosses
  // it, at the same reach.
  const double angle = SimTK::Pi / 4, speed = 0.3;
  ground::GroundSpec spec;
  ground::HeightFeature kerb{ground::HeightFeature::Shape::Step, 1.2, 0.03};
  kerb.angle = angle;
  spec.features.push_back(kerb);
  const ground::GroundProfile profile(spec);
  const ground::Edge edge = profile.edgesNear(1.2, 0, 0.01).at(0);
  model::RigOptions options;
  options.vehicle.ground = std::make_shared<const ground::GroundProfile>(spec);
  model::Rig rig(shippedVehicle(), options);
  const vehicle::VehicleModel& v = rig.vehicle();
  testing::SpeedRamp setpoint;
  setpoint.speed = [=](double) { return speed; };
  setpoint.distance = [=](double t) { return speed * t; };
  auto* feedback = new testing::PaperFeedback(v, setpoint, 1e-3);
  rig.system().addEventHandler(feedback);
  SimTK::State s = rig.restingState(speed);
  feedback->apply(s);
  const double R = v.spec().wheel.radius, track = v.spec().geometry.trackWidth;
  const double startLeft = v.wheel(Side::Left).getBodyOriginLocation(s)[0];
  struct Meeting {
    double time = -1, yaw = 0;
    double corner = 0, reach = 0;  ///< the edge's crossing of the wheel plane, the rim's reach at 3 cm [m]
  };
  std::array<Meeting, 2> met;
  advance(rig.system(), s, 4.0, accurate(1e-5), 0.002, [&](const SimTK::State& x) {
    for (Side side : kBothSides) {
      Meeting& m = met[static_cast<std::size_t>(side)];
      if (m.time >= 0) continue;
      for (const vehicle::TireContact& c : v.tire(side).contacts(x)) {
        if (!c.edge) continue;
        const SimTK::Transform& X = v.wheel(side).getBodyTransform(x);
        SimTK::Vec3 heading = SimTK::cross(SimTK::Vec3(0, 1, 0), X.R().z());
        heading /= heading.norm();
        const double across = edge.cosine * heading[0] - edge.sine * heading[2];
        m = {x.getTime(), v.sensors().imu(x).yaw, -edge.distance(X.p()[0], X.p()[2]) / across,
             std::sqrt(R * R - std::pow(X.p()[1] - 0.03, 2))};
      }
    }
  });
  const Meeting &left = met[0], &right = met[1];
  ASSERT_GE(left.time, 0);
  ASSERT_GE(right.time, 0) << "the right wheel never met the kerb";
  RecordProperty("left_meets_s", std::to_string(left.time));
  RecordProperty("right_meets_s", std::to_string(right.time));
  RecordProperty("yaw_at_right_deg", std::to_string(right.yaw * 180 / SimTK::Pi));
  // Within a sample's travel (2 ms at 0.3 m/s; the right wheel arrives at up to 2 m/s).
  EXPECT_NEAR(left.corner, left.reach, 0.002);
  EXPECT_NEAR(right.corner, right.reach, 0.006);
  const double leftPredicted = (kerb.xAt(0, -track / 2) - left.reach - startLeft) / speed;
  // The paper's feedback trails its distance reference by about 14 mm at 0.3 m/s (0.047 s).
  EXPECT_NEAR(left.time, leftPredicted, 0.06);
  EXPECT_GT(right.time - left.time, 0.5);  // a track width later in some form: not at once
}

}  // namespace
}  // namespace ridersim

// The tires on uneven ground (vehicle/tire_force.h with ground/ground_profile.h), against mechanics
// that hold exactly: without dissipation the energy is conserved over grades, a bump and a kerb
// (the contact forces derive from the springs' potential); on a frictionless grade the system's
// momentum along the slope grows at exactly M·g·sin(beta) (only normal forces act besides gravity).

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "ground/ground_profile.h"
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

}  // namespace
}  // namespace ridersim

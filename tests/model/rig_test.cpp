// The assembled vehicle (model/rig.h): mass properties against Table IV, the drivetrain, resting on the
// ground, and the handles a driver builder needs.

#include <gtest/gtest.h>

#include <cmath>

#include "rig_test_support.h"

namespace ridersim {
namespace {

using testing::accurate;
using testing::advance;
using testing::shippedVehicle;

/// Mass, COM height above the axle and pitch inertia about the COM of a set of bodies (Ground frame).
struct Lumped {
  double mass = 0, comAboveAxle = 0, pitchInertia = 0;
};

Lumped lump(const SimTK::State& s, const std::vector<SimTK::MobilizedBody>& bodies, double axleHeight) {
  double m = 0;
  SimTK::Vec3 moment(0);
  for (const SimTK::MobilizedBody& b : bodies) {
    const SimTK::MassProperties& mp = b.getBodyMassProperties(s);
    m += mp.getMass();
    moment += mp.getMass() * b.findStationLocationInGround(s, mp.getMassCenter());
  }
  const SimTK::Vec3 com = moment / m;
  double J = 0;
  for (const SimTK::MobilizedBody& b : bodies) {
    const SimTK::MassProperties& mp = b.getBodyMassProperties(s);
    const SimTK::Rotation& R = b.getBodyRotation(s);
    const SimTK::Mat33 central = R * mp.calcCentralInertia().toMat33() * ~R;
    const SimTK::Vec3 d = b.findStationLocationInGround(s, mp.getMassCenter()) - com;
    J += central(2, 2) + mp.getMass() * (d[0] * d[0] + d[1] * d[1]);
  }
  return {m, com[1] - axleHeight, J};
}

TEST(Rig, ChassisAndRigidDriverGiveTableIVsLumpedBody) {
  const vehicle::VehicleSpec spec = shippedVehicle();
  model::Rig rig(spec);
  const SimTK::State s = rig.restingState();
  const vehicle::VehicleModel& v = rig.vehicle();
  const double axle = v.chassis().getBodyOriginLocation(s)[1];
  // The base of Table IV: chassis body and the two rotors carved out of it, and the driver.
  const Lumped body = lump(s, {v.chassis(), v.rotor(Side::Left), v.rotor(Side::Right), rig.lumpedDriver()}, axle);
  EXPECT_NEAR(body.mass, 89, 0.01 * 89);
  EXPECT_NEAR(body.comAboveAxle, 0.71, 0.01 * 0.71);
  EXPECT_NEAR(body.pitchInertia, 30.19, 0.01 * 30.19);
  // The wheels, which Table IV lists apart.
  for (Side side : kBothSides) {
    const SimTK::MassProperties& w = v.wheel(side).getBodyMassProperties(s);
    EXPECT_DOUBLE_EQ(w.getMass(), 3);
    EXPECT_DOUBLE_EQ(w.getUnitInertia().getMoments()[2] * w.getMass(), 0.07);
  }
  // The whole system: chassis 22 (rotors included) + driver 67 + wheels 2·3.
  EXPECT_NEAR(rig.totalMass(s), 95, 1e-9);
}

TEST(Rig, RestingStateStandsOnTheTiresAndRollsWithoutSlip) {
  const vehicle::VehicleSpec spec = shippedVehicle();
  model::Rig rig(spec);
  const SimTK::State s = rig.restingState(1.5);
  const vehicle::VehicleModel& v = rig.vehicle();
  double load = 0;
  for (Side side : kBothSides) {
    const vehicle::TireContact c = v.tire(side).contact(s);
    ASSERT_TRUE(c.touching);
    load += c.normalForce;
    EXPECT_NEAR(c.slipSpeed, 0, 1e-12);
    EXPECT_NEAR(c.forwardSpeed, 1.5, 1e-12);
    EXPECT_NEAR(v.rotor(side).getOneU(s, SimTK::MobilizerUIndex(0)),
                v.gearRatio() * v.wheel(side).getOneU(s, SimTK::MobilizerUIndex(0)), 1e-12);
  }
  EXPECT_NEAR(load, 95 * spec.gravity, 1e-9 * load);
}

TEST(Rig, DriverAttachmentPointsAreWhereTheSpecPutsThem) {
  const vehicle::VehicleSpec spec = shippedVehicle();
  model::Rig rig(spec, model::RigOptions{{}, false});
  const vehicle::VehicleModel& v = rig.vehicle();
  EXPECT_FALSE(rig.hasLumpedDriver());
  EXPECT_DOUBLE_EQ(v.platformStance().p()[1], spec.geometry.platformTopAboveAxle);
  EXPECT_DOUBLE_EQ(v.gripStation(Side::Left)[2], -spec.geometry.gripHalfSpacing);
  EXPECT_DOUBLE_EQ(v.gripStation(Side::Right)[2], spec.geometry.gripHalfSpacing);
  EXPECT_DOUBLE_EQ(v.gripStation(Side::Right)[1], spec.geometry.gripAboveAxle);
  // A body welded at the stance frame is part of the system.
  const SimTK::Body::Rigid foot(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(0.01)));
  SimTK::MobilizedBody::Weld(rig.updVehicle().updChassis(), v.platformStance(), foot, SimTK::Transform());
  const SimTK::State s = rig.restingState();
  EXPECT_NEAR(rig.totalMass(s), 22 + 6 + 1, 1e-9);
}

TEST(Rig, StaticLoadSettlesOnTheTires) {
  const vehicle::VehicleSpec spec = shippedVehicle();
  model::Rig rig(spec);
  SimTK::State s = rig.restingState();
  const vehicle::VehicleModel& v = rig.vehicle();
  // Dropped from 2 mm above its resting height, it bounces and settles.
  v.chassis().setQToFitTranslation(s, v.chassis().getBodyOriginLocation(s) + SimTK::Vec3(0, 2e-3, 0));
  advance(rig.system(), s, 0.6, accurate(), 0.6);
  rig.system().realize(s, SimTK::Stage::Velocity);
  const vehicle::TireSpec& tire = spec.defaultTire();
  double load = 0;
  for (Side side : kBothSides) {
    const vehicle::TireContact c = v.tire(side).contact(s);
    load += c.normalForce;
    const double expected = std::pow(c.normalForce / tire.verticalStiffness, 1 / tire.verticalExponent);
    EXPECT_NEAR(c.deflection, expected, 1e-4 * expected);
  }
  const double weight = 95 * spec.gravity;
  EXPECT_NEAR(load, weight, 1e-3 * weight);
  // Still upright: the rigid load's COM is over the axle.
  EXPECT_LT(std::abs(v.sensors().imu(s).pitch), 1e-6);
}

TEST(Rig, RotorTurnsNTimesTheWheelAtAllTimes) {
  const vehicle::VehicleSpec spec = shippedVehicle();
  model::Rig rig(spec, model::RigOptions{{}, false});
  const vehicle::VehicleModel& v = rig.vehicle();
  SimTK::State s = rig.restingState(0.5);
  v.motors().setCommand(s, Side::Left, 3);
  v.motors().setCommand(s, Side::Right, -1);
  const double n = v.gearRatio();
  double largest = 0;
  advance(rig.system(), s, 1.0, accurate(1e-5), 0.01, [&](const SimTK::State& st) {
    for (Side side : kBothSides) {
      const double qr = v.rotor(side).getOneQ(st, SimTK::MobilizerQIndex(0));
      const double qw = v.wheel(side).getOneQ(st, SimTK::MobilizerQIndex(0));
      EXPECT_NEAR(qr, n * qw, 1e-9 * (1 + std::abs(qr)));
      largest = std::max(largest, std::abs(qr));
    }
  });
  EXPECT_GT(largest, 10.0);  // the rotors did turn (more than a revolution and a half)
}

TEST(Rig, WheelTorqueIsNTimesTheMotorTorque) {
  // Chassis held in place over the ground, wheels driven against their tires (a treadmill): in the
  // steady state the torque the gear delivers to the wheel balances the tire's moment about the axle.
  const vehicle::VehicleSpec spec = shippedVehicle();
  model::Rig rig(spec, model::RigOptions{{}, false});
  const vehicle::VehicleModel& v = rig.vehicle();
  const double wheelLoad = 28 * spec.gravity / 2;
  const double height = spec.wheel.radius - v.tireLaw().staticDeflection(wheelLoad);
  SimTK::Constraint::Weld(rig.matter().Ground(), SimTK::Transform(SimTK::Vec3(0, height, 0)),
                          rig.updVehicle().updChassis(), SimTK::Transform());
  SimTK::State s = rig.restingState();
  const double tau = 1.5;
  for (Side side : kBothSides) v.motors().setCommand(s, side, tau);
  advance(rig.system(), s, 0.3, accurate(1e-8), 0.3);
  rig.system().realize(s, SimTK::Stage::Acceleration);
  const double n = v.gearRatio();
  for (Side side : kBothSides) {
    const vehicle::TireContact c = v.tire(side).contact(s);
    const double leverArm = spec.wheel.radius - c.deflection;
    EXPECT_NEAR(c.longitudinalForce * leverArm + c.rollingMoment, n * tau, 1e-6 * n * tau);
    // The gear's own reactions: mobility forces on (rotor, wheel), constraint sign.
    const SimTK::Vector f = v.gear(side).getConstrainedMobilityForcesAsVector(s);
    ASSERT_EQ(f.size(), 2);
    EXPECT_NEAR(f[0], tau, 1e-6 * tau);
    EXPECT_NEAR(f[1], -n * tau, 1e-6 * n * tau);
  }
}

}  // namespace
}  // namespace ridersim

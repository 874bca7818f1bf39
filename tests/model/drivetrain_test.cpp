// The reduced drivetrain (vehicle/vehicle_model.h, ReducedDrivetrain): one body per wheel standing for
// the wheel and its rotor, no gear constraint. It must give the equations of motion of the model with
// rotor bodies and a gear constraint, in any state: rolling, pitching, yawing and rolling over at once
// (the rotors' gyroscopic torques), with the motors driving and the tires slipping.

#include <gtest/gtest.h>

#include <cmath>

#include "rig_test_support.h"

namespace ridersim {
namespace {

using testing::shippedVehicle;

struct Accelerations {
  SimTK::Vec3 chassisAngular, chassisLinear;
  double wheelSpin[2];  ///< true wheel spin acceleration relative to the chassis [rad/s²]
  double motorShaftSpeed[2];
  double longitudinalForce[2];
};

/// Puts the rig in one moving state (the same for either drivetrain) with the motors commanded, and
/// reads what the dynamics give.
Accelerations accelerationsOf(vehicle::GearConstraint gear) {
  model::RigOptions options;
  options.vehicle.gear = gear;
  model::Rig rig(shippedVehicle(), options);
  const vehicle::VehicleModel& v = rig.vehicle();
  SimTK::State s = rig.restingState(1.5);
  v.chassis().setUToFitAngularVelocity(s, SimTK::Vec3(0.3, 0.8, -1.2));  // roll, yaw and pitch rates
  const double s_w = v.wheelSpinScale(), n = v.gearRatio();
  const double spin[2] = {5.0, 8.0};  // wheel spin relative to the chassis [rad/s]: slipping, turning
  for (Side side : kBothSides) {
    const int k = sideIndex(side);
    v.wheel(side).setOneU(s, SimTK::MobilizerUIndex(0), s_w * spin[k]);
    if (v.hasRotorBodies()) v.rotor(side).setOneU(s, SimTK::MobilizerUIndex(0), n * spin[k]);
  }
  v.motors().setCommand(s, Side::Left, 2.0);
  v.motors().setCommand(s, Side::Right, -1.0);
  rig.system().realize(s, SimTK::Stage::Acceleration);
  Accelerations a;
  a.chassisAngular = v.chassis().getBodyAngularAcceleration(s);
  a.chassisLinear = v.chassis().getBodyOriginAcceleration(s);
  for (Side side : kBothSides) {
    const int k = sideIndex(side);
    a.wheelSpin[k] = v.wheel(side).getOneUDot(s, SimTK::MobilizerUIndex(0)) / s_w;
    a.motorShaftSpeed[k] = v.motors().shaftSpeed(s, side);
    a.longitudinalForce[k] = v.tire(side).contact(s).longitudinalForce;
  }
  return a;
}

TEST(Drivetrain, ReducedInertiaGivesTheEquationsOfMotionOfRotorBodiesOnAGearConstraint) {
  const Accelerations exact = accelerationsOf(vehicle::GearConstraint::SpeedCoupler);
  const Accelerations reduced = accelerationsOf(vehicle::GearConstraint::ReducedInertia);
  EXPECT_LT((reduced.chassisAngular - exact.chassisAngular).norm(), 1e-9 * exact.chassisAngular.norm());
  EXPECT_LT((reduced.chassisLinear - exact.chassisLinear).norm(), 1e-9 * exact.chassisLinear.norm());
  EXPECT_GT(exact.chassisAngular.norm(), 0.1);  // a state that moves
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(reduced.wheelSpin[k], exact.wheelSpin[k], 1e-9 * std::abs(exact.wheelSpin[k])) << k;
    EXPECT_NEAR(reduced.motorShaftSpeed[k], exact.motorShaftSpeed[k], 1e-12 * std::abs(exact.motorShaftSpeed[k]));
    EXPECT_NEAR(reduced.longitudinalForce[k], exact.longitudinalForce[k], 1e-9 * std::abs(exact.longitudinalForce[k]));
    EXPECT_GT(std::abs(exact.longitudinalForce[k]), 1.0);  // the tires slip: their moment is in play
  }
}

// The naive folding (rotor inertia N²·J_r on the wheel, rotors massless) is measurably different in
// the same state: the test above would catch a reduced drivetrain that only folded the rotor in.
TEST(Drivetrain, FoldingTheRotorIntoTheWheelIsNotTheSame) {
  vehicle::VehicleSpec folded = shippedVehicle();
  const double n = folded.transmission.totalRatio();
  folded.wheel.spinInertia += n * n * folded.motor.rotorInertia;
  folded.wheel.diameterInertia += n * n * folded.motor.rotorInertia / 2;  // still a rigid body
  model::RigOptions options;
  options.vehicle.rotorBodies = false;
  model::Rig rig(folded, options);
  const vehicle::VehicleModel& v = rig.vehicle();
  SimTK::State s = rig.restingState(1.5);
  v.chassis().setUToFitAngularVelocity(s, SimTK::Vec3(0.3, 0.8, -1.2));
  for (Side side : kBothSides) v.wheel(side).setOneU(s, SimTK::MobilizerUIndex(0), side == Side::Left ? 5.0 : 8.0);
  v.motors().setCommand(s, Side::Left, 2.0);
  v.motors().setCommand(s, Side::Right, -1.0);
  rig.system().realize(s, SimTK::Stage::Acceleration);
  const Accelerations exact = accelerationsOf(vehicle::GearConstraint::SpeedCoupler);
  EXPECT_GT((v.chassis().getBodyAngularAcceleration(s) - exact.chassisAngular).norm(),
            1e-3 * exact.chassisAngular.norm());
}

}  // namespace
}  // namespace ridersim

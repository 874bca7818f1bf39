// The encoder and IMU readings, their signs (those of the planar model), and the motors' reported
// saturation inside the model.

#include <gtest/gtest.h>

#include <cmath>

#include "rig_test_support.h"

namespace ridersim {
namespace {

using testing::accurate;
using testing::advance;
using testing::shippedVehicle;

TEST(Sensors, PitchAndWheelAnglesArePositiveForwardAsInThePlanarModel) {
  model::Rig rig(shippedVehicle());
  const vehicle::VehicleModel& v = rig.vehicle();
  SimTK::State s = rig.restingState();
  // Pitch forward by 0.1 rad (about -z): the handlebar moves forward.
  v.chassis().setQToFitRotation(s, SimTK::Rotation(-0.1, SimTK::ZAxis));
  v.chassis().setUToFitAngularVelocity(s, SimTK::Vec3(0, 0, -0.5));
  const double n = v.gearRatio();
  for (Side side : kBothSides) {
    v.wheel(side).setOneQ(s, SimTK::MobilizerQIndex(0), 0.2);
    v.rotor(side).setOneQ(s, SimTK::MobilizerQIndex(0), n * 0.2);
  }
  rig.system().realize(s, SimTK::Stage::Velocity);
  const vehicle::ImuReading imu = v.sensors().imu(s);
  EXPECT_NEAR(imu.pitch, 0.1, 1e-12);
  EXPECT_NEAR(imu.pitchRate, 0.5, 1e-12);
  EXPECT_NEAR(imu.roll, 0, 1e-12);
  EXPECT_GT(v.chassis().findStationLocationInGround(s, v.gripStation(Side::Left))[0],
            shippedVehicle().geometry.gripForward);
  const vehicle::EncoderReading enc = v.sensors().encoder(s, Side::Right);
  EXPECT_NEAR(enc.rotorAngle, n * 0.2, 1e-12);
  EXPECT_NEAR(enc.wheelAngle, 0.2, 1e-12);
  // A forward-rolling wheel turns forward relative to the chassis (resting state at 1 m/s).
  const SimTK::State rolling = rig.restingState(1.0);
  EXPECT_GT(v.sensors().encoder(rolling, Side::Left).wheelSpeed, 4.0);
}

TEST(Sensors, ImuReadsRollAndYawRate) {
  model::Rig rig(shippedVehicle());
  const vehicle::VehicleModel& v = rig.vehicle();
  SimTK::State s = rig.restingState();
  v.chassis().setQToFitRotation(s, SimTK::Rotation(SimTK::BodyRotationSequence, 0.3, SimTK::YAxis, 0,
                                                   SimTK::ZAxis, 0.05, SimTK::XAxis));
  v.chassis().setUToFitAngularVelocity(s, SimTK::Vec3(0, 0.7, 0));
  rig.system().realize(s, SimTK::Stage::Velocity);
  const vehicle::ImuReading imu = v.sensors().imu(s);
  EXPECT_NEAR(imu.yaw, 0.3, 1e-12);
  EXPECT_NEAR(imu.roll, 0.05, 1e-12);
  EXPECT_NEAR(imu.pitch, 0, 1e-12);
  // The gyro reads in the chassis frame: a vertical 0.7 rad/s seen from a chassis rolled by 0.05.
  EXPECT_NEAR(imu.yawRate, 0.7 * std::cos(0.05), 1e-12);
  EXPECT_NEAR(imu.rollRate, 0, 1e-12);
}

TEST(Sensors, EncoderQuantisesToItsCounts) {
  vehicle::VehicleSpec spec = shippedVehicle();
  spec.sensors.encoderCountsPerRev = 4096;
  model::Rig rig(spec);
  const vehicle::VehicleModel& v = rig.vehicle();
  SimTK::State s = rig.restingState();
  const double angle = 1.2345;
  v.rotor(Side::Left).setOneQ(s, SimTK::MobilizerQIndex(0), angle);
  rig.system().realize(s, SimTK::Stage::Velocity);
  const vehicle::EncoderReading enc = v.sensors().encoder(s, Side::Left);
  EXPECT_EQ(enc.counts, static_cast<long long>(std::floor(angle / (2 * M_PI) * 4096)));
  EXPECT_LE(angle - enc.rotorAngle, 2 * M_PI / 4096);
  EXPECT_GE(angle - enc.rotorAngle, 0);
}

TEST(Motors, SaturationInsideTheModelIsReported) {
  // Chassis held over the ground and a command beyond the peak torque: the wheels spin up against
  // their tires until the drive's speed limit holds the rotors just below the rated speed.
  const vehicle::VehicleSpec spec = shippedVehicle();
  model::Rig rig(spec, model::RigOptions{{}, false});
  const vehicle::VehicleModel& v = rig.vehicle();
  const double height = spec.wheel.radius - v.tireLaw().staticDeflection(28 * spec.gravity / 2);
  SimTK::Constraint::Weld(rig.matter().Ground(), SimTK::Transform(SimTK::Vec3(0, height, 0)),
                          rig.updVehicle().updChassis(), SimTK::Transform());
  SimTK::State s = rig.restingState();
  for (Side side : kBothSides) v.motors().setCommand(s, side, 30);
  rig.system().realize(s, SimTK::Stage::Velocity);
  vehicle::MotorOutput out = v.motors().output(s, Side::Left);
  EXPECT_TRUE(out.torqueLimited);
  EXPECT_DOUBLE_EQ(out.applied, spec.motor.peakTorque);
  advance(rig.system(), s, 0.3, accurate(1e-6), 0.3);
  rig.system().realize(s, SimTK::Stage::Velocity);
  out = v.motors().output(s, Side::Left);
  const double speed = v.motors().shaftSpeed(s, Side::Left);
  EXPECT_TRUE(out.speedLimited);
  EXPECT_GT(speed, spec.motor.ratedSpeed - spec.motor.speedLimitTaper);
  EXPECT_LT(speed, spec.motor.ratedSpeed);
  EXPECT_LT(out.applied, spec.motor.peakTorque);
}

}  // namespace
}  // namespace ridersim

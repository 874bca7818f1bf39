// The drive's torque and speed limits, always reported (vehicle/motor_limits.h).

#include <gtest/gtest.h>

#include "core/paths.h"
#include "core/units.h"
#include "vehicle/motor_limits.h"
#include "vehicle/vehicle_loader.h"

namespace ridersim {
namespace {

vehicle::MotorSpec shippedMotor() { return vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml")).spec.motor; }

TEST(MotorLimits, PassesTorquesWithinTheLimits) {
  const vehicle::MotorOutput out = vehicle::limitMotorTorque(shippedMotor(), -6.8, 100);
  EXPECT_DOUBLE_EQ(out.applied, -6.8);
  EXPECT_FALSE(out.saturated());
}

TEST(MotorLimits, ClampsAtThePeakTorqueAndSaysSo) {
  const vehicle::MotorOutput out = vehicle::limitMotorTorque(shippedMotor(), 30, 0);
  EXPECT_DOUBLE_EQ(out.applied, 20.4);
  EXPECT_TRUE(out.torqueLimited);
  EXPECT_FALSE(out.speedLimited);
}

TEST(MotorLimits, TapersDrivingTorqueToZeroAtTheRatedSpeed) {
  const vehicle::MotorSpec m = shippedMotor();
  const double rated = 2050 * units::kRpm, band = 100 * units::kRpm;
  // Halfway into the taper band, half the peak torque is left for driving.
  vehicle::MotorOutput out = vehicle::limitMotorTorque(m, 20, rated - band / 2);
  EXPECT_NEAR(out.applied, 10.2, 1e-9);
  EXPECT_TRUE(out.speedLimited);
  EXPECT_FALSE(out.torqueLimited);
  out = vehicle::limitMotorTorque(m, -5, -(rated + 1));
  EXPECT_DOUBLE_EQ(out.applied, 0);
  EXPECT_TRUE(out.speedLimited);
  // Braking is always allowed, up to the peak torque.
  out = vehicle::limitMotorTorque(m, -5, rated + 50);
  EXPECT_DOUBLE_EQ(out.applied, -5);
  EXPECT_FALSE(out.saturated());
  // Below the band the speed does not matter.
  EXPECT_DOUBLE_EQ(vehicle::limitMotorTorque(m, 20, rated - 1.01 * band).applied, 20);
}

}  // namespace
}  // namespace ridersim

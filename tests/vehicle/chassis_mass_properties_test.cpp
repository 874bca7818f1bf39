// The chassis derived from Table IV and the driver (vehicle/chassis_mass_properties.h).

#include <gtest/gtest.h>

#include "core/paths.h"
#include "vehicle/chassis_mass_properties.h"
#include "vehicle/vehicle_loader.h"

namespace ridersim {
namespace {

TEST(ChassisMassProperties, FollowFromTableIVAndTheDriverByHand) {
  const vehicle::VehicleSpec spec = vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml")).spec;
  const vehicle::ChassisMassProperties c = vehicle::deriveChassisMassProperties(spec);
  // 89 - 67 = 22 kg; (89·0.71 - 67·0.971)/22 = -0.084864 m;
  // 30.19 - 11.70 - 67·0.261² - 22·(0.71 + 0.084864)² = 0.026113 kg·m².
  EXPECT_NEAR(c.mass, 22, 1e-12);
  EXPECT_NEAR(c.comAboveAxle, -0.0848636, 1e-6);
  EXPECT_NEAR(c.pitchInertia, 0.0261126, 1e-6);
  // Equivalent box of the base's width 0.42 m and aspect 0.40 : 0.10.
  EXPECT_NEAR(c.rollInertia, 0.0261126 * 0.01 / 0.17 + 22 * 0.42 * 0.42 / 12, 1e-7);
  EXPECT_NEAR(c.yawInertia, 0.0261126 * 0.16 / 0.17 + 22 * 0.42 * 0.42 / 12, 1e-7);
  // A physically valid inertia: each principal moment at most the sum of the other two.
  EXPECT_LE(c.rollInertia, c.yawInertia + c.pitchInertia);
  EXPECT_LE(c.yawInertia, c.rollInertia + c.pitchInertia);
  EXPECT_LE(c.pitchInertia, c.rollInertia + c.yawInertia);
}

}  // namespace
}  // namespace ridersim

// The paper's tire equations as read in vehicle/tire_law.h.

#include <gtest/gtest.h>

#include <cmath>

#include "core/paths.h"
#include "vehicle/tire_law.h"
#include "vehicle/vehicle_loader.h"

namespace ridersim {
namespace {

vehicle::TireLaw paperTire() {
  const vehicle::VehicleSpec spec = vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml")).spec;
  return vehicle::TireLaw(spec.tireSet("paper-table-II"), spec.wheel.radius);
}

TEST(TireLaw, FrictionCurvePassesTableIIsPointsAndIsOdd) {
  const vehicle::TireLaw t = paperTire();
  EXPECT_DOUBLE_EQ(t.frictionCoefficient(0), 0);
  EXPECT_DOUBLE_EQ(t.frictionCoefficient(3.0), 0.95);
  EXPECT_DOUBLE_EQ(t.frictionCoefficient(6.0), 0.75);
  EXPECT_DOUBLE_EQ(t.frictionCoefficient(20.0), 0.75);
  // Halfway between the static and dynamic speeds, the cubic step is halfway.
  EXPECT_NEAR(t.frictionCoefficient(4.5), 0.85, 1e-12);
  for (double v : {0.01, 0.7, 2.9, 3.3, 5.0, 9.0}) EXPECT_DOUBLE_EQ(t.frictionCoefficient(-v), -t.frictionCoefficient(v));
}

TEST(TireLaw, FrictionCurveIsSmoothWithTheSlipDampingAtZero) {
  const vehicle::TireLaw t = paperTire();
  const double h = 1e-6;
  const auto slope = [&](double v) { return (t.frictionCoefficient(v + h) - t.frictionCoefficient(v - h)) / (2 * h); };
  // 1.5·mu_s/v_mus at zero slip (the cubic step from -mu_s to +mu_s over ±v_mus).
  EXPECT_NEAR(slope(0), 1.5 * 0.95 / 3.0, 1e-6);
  EXPECT_NEAR(t.slipDamping(1.0), 1.5 * 0.95 / 3.0, 1e-12);
  // Flat where the pieces meet: no kink at v_mus or v_mud.
  EXPECT_NEAR(slope(3.0), 0, 1e-5);
  EXPECT_NEAR(slope(6.0), 0, 1e-5);
}

TEST(TireLaw, LateralForceHasTheCorneringStiffnessAndSaturates) {
  const vehicle::TireLaw t = paperTire();
  const double fz = 500, a = 1e-7;
  // Initial slope k_alpha = 50 N/deg, opposing the slip angle.
  EXPECT_NEAR(t.lateralForce(a, fz) / a, -50 * 180 / M_PI, 1e-3);
  EXPECT_NEAR(t.lateralForce(-1.5, fz), 0.95 * fz * (1 - std::exp(-50 * 180 / M_PI * 1.5 / (0.95 * fz))), 1e-9);
  EXPECT_GT(t.lateralForce(-1.5, fz), 0.99 * 0.95 * fz);
  // Slip angle: atan(v_y/|v_x|) when rolling, bounded at standstill.
  EXPECT_NEAR(t.slipAngle(0.1, 2.0), std::atan(0.1 / std::sqrt(4.0 + 0.01)), 1e-12);
  EXPECT_NEAR(t.slipAngle(0.05, 0.0), std::atan(0.5), 1e-12);
}

TEST(TireLaw, VerticalForceNeverPullsAndInvertsToTheStaticDeflection) {
  const vehicle::TireLaw t = paperTire();
  EXPECT_EQ(t.normalForce(-1e-3, 0), 0);
  EXPECT_EQ(t.normalForce(1e-4, -10.0), 0);  // fast rebound: the damper does not pull
  // 206 N/mm^1.1: 206 N at 1 mm, 206·2^1.1 at 2 mm, plus 2.06 N·s/mm damping.
  EXPECT_NEAR(t.normalForce(1e-3, 0), 206, 1e-9);
  EXPECT_NEAR(t.normalForce(2e-3, 0.01), 206 * std::pow(2, 1.1) + 2060 * 0.01, 1e-9);
  EXPECT_NEAR(t.staticDeflection(206 * std::pow(2, 1.1)), 2e-3, 1e-15);
  // The spring's energy is the integral of its force.
  const double d = 2e-3, h = 1e-8;
  EXPECT_NEAR((t.springEnergy(d + h) - t.springEnergy(d - h)) / (2 * h), t.normalForce(d, 0), 1e-5);
}

TEST(TireLaw, RollingResistanceOpposesRollingAndFadesAtRest) {
  const vehicle::TireLaw t = paperTire();
  const double v0 = t.spec().rollingStandstillSpeed;
  EXPECT_NEAR(t.rollingMoment(500, 5.0), 0.01 * 500 * 0.22 * 5 / std::sqrt(25 + v0 * v0), 1e-12);
  EXPECT_DOUBLE_EQ(t.rollingMoment(500, -5.0), -t.rollingMoment(500, 5.0));
  EXPECT_DOUBLE_EQ(t.rollingMoment(500, 0.0), 0);
}

// The rolling resistance fades in over a standstill speed of its own: set apart from the slip angle's,
// at 1 cm/s of rolling it is 0.894 of f_v·F_z·R with v0 = 5 mm/s where the shared 100 mm/s gives
// 0.0995, and the slip angle keeps its own v0.
TEST(TireLaw, RollingResistanceHasAStandstillSpeedApartFromTheSlipAngles) {
  const vehicle::VehicleSpec spec = vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml")).spec;
  vehicle::TireSpec own = spec.tireSet("paper-table-II"), shared = own;
  shared.rollingStandstillSpeed = shared.standstillSpeed;
  own.rollingStandstillSpeed = 0.005;
  const vehicle::TireLaw sharedLaw(shared, spec.wheel.radius), apart(own, spec.wheel.radius);
  const double full = 0.01 * 500 * 0.22;
  EXPECT_NEAR(sharedLaw.rollingMoment(500, 0.01) / full, 0.01 / std::sqrt(0.01 * 0.01 + 0.1 * 0.1), 1e-12);
  EXPECT_NEAR(apart.rollingMoment(500, 0.01) / full, 0.01 / std::sqrt(0.01 * 0.01 + 0.005 * 0.005), 1e-12);
  EXPECT_DOUBLE_EQ(apart.slipAngle(0.01, 0.02), sharedLaw.slipAngle(0.01, 0.02));
}

// The damping the automatic step counts is the rolling moment's slope about the axle at standstill:
// with w = Omega·R_e, dM_y/dOmega at Omega = 0 by central differences, for the shipped 20 mm/s and
// a tenth of it; and none with the rolling resistance switched off.
TEST(TireLaw, TheRollingDampingIsTheRollingMomentsSlopeAtStandstill) {
  const vehicle::VehicleSpec spec = vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml")).spec;
  const double Re = 0.2178, load = 480, h = 1e-7;
  for (double v0 : {0.02, 0.002}) {
    vehicle::TireSpec tire = spec.defaultTire();
    tire.rollingStandstillSpeed = v0;
    const vehicle::TireLaw t(tire, spec.wheel.radius);
    const double slope = (t.rollingMoment(load, h * Re) - t.rollingMoment(load, -h * Re)) / (2 * h);
    EXPECT_NEAR(t.rollingDamping(load, Re), slope, 1e-6 * slope) << v0;
    EXPECT_NEAR(t.rollingDamping(load, Re), 0.01 * load * 0.22 * Re / v0, 1e-9) << v0;
  }
  const vehicle::TireLaw off(spec.defaultTire(), spec.wheel.radius, vehicle::TireSwitches{true, true, false});
  EXPECT_EQ(off.rollingDamping(load, Re), 0);
}

TEST(TireLaw, SwitchesTurnTheDissipativePartsOff) {
  const vehicle::VehicleSpec spec = vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml")).spec;
  const vehicle::TireLaw t(spec.defaultTire(), spec.wheel.radius, vehicle::TireSwitches{false, false, false});
  EXPECT_NEAR(t.normalForce(1e-3, 5.0), 206, 1e-9);
  EXPECT_EQ(t.longitudinalForce(0.5, 500), 0);
  EXPECT_EQ(t.lateralForce(0.5, 500), 0);
  EXPECT_EQ(t.rollingMoment(500, 2.0), 0);
}

}  // namespace
}  // namespace ridersim

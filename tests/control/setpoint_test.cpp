// Reference profiles (speed and yaw-rate set-points) and the driver-assigned set-point.

#include <gtest/gtest.h>

#include "control/speed_setpoint.h"

namespace ridersim {
namespace {

// The paper's scenario A: hold, then 1 m/s² up to 1.8 m/s.
control::ReferenceProfile paperRamp() {
  control::ReferenceProfile p(0.0);
  p.hold(1.0);
  p.rampAtRate(1.8, 1.0);
  p.hold(5.0);
  return p;
}

TEST(ReferenceProfile, RampReachesItsTargetAtTheGivenRate) {
  const control::ReferenceProfile p = paperRamp();
  EXPECT_DOUBLE_EQ(p.value(0.5), 0.0);
  EXPECT_DOUBLE_EQ(p.value(1.9), 0.9);
  EXPECT_DOUBLE_EQ(p.slope(1.9), 1.0);
  EXPECT_DOUBLE_EQ(p.value(2.8), 1.8);
  EXPECT_DOUBLE_EQ(p.slope(3.0), 0.0);
  EXPECT_DOUBLE_EQ(p.value(100), 1.8);
  EXPECT_DOUBLE_EQ(p.endTime(), 7.8);
}

TEST(ReferenceProfile, IntegralIsTheDistanceCovered) {
  const control::ReferenceProfile p = paperRamp();
  // Hand: ramp covers 1.8²/(2·1) = 1.62 m by t = 2.8 s; then 1.8 m/s.
  EXPECT_NEAR(p.integral(2.8), 1.62, 1e-12);
  EXPECT_NEAR(p.integral(4.8), 1.62 + 3.6, 1e-12);
  EXPECT_NEAR(p.integral(10.0), 1.62 + 1.8 * 7.2, 1e-12);
  // Against a fine midpoint sum.
  double sum = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) sum += p.value((i + 0.5) * 5.0 / n) * 5.0 / n;
  EXPECT_NEAR(p.integral(5.0), sum, 1e-8);
}

TEST(ReferenceProfile, StepsAndTables) {
  control::ReferenceProfile p(0.0);
  p.hold(1.0);
  p.step(2.0);
  p.table({0, 1, 3}, {2.0, 0.0, 1.0});
  EXPECT_DOUBLE_EQ(p.value(0.999), 0.0);
  EXPECT_DOUBLE_EQ(p.value(1.0), 2.0);
  EXPECT_DOUBLE_EQ(p.value(1.5), 1.0);
  EXPECT_DOUBLE_EQ(p.value(3.0), 0.5);
  EXPECT_NEAR(p.integral(2.0), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.maxAbsValue(), 2.0);
}

TEST(SpeedSetpoint, ExternalProfileIgnoresThePitch) {
  const control::SpeedSetpoint s = control::SpeedSetpoint::external(paperRamp());
  const control::SpeedReference a = s.next({}, 2.0, 0.3, 1e-3), b = s.next({}, 2.0, -0.3, 1e-3);
  EXPECT_DOUBLE_EQ(a.speed, 1.0);
  EXPECT_DOUBLE_EQ(a.speed, b.speed);
  EXPECT_NEAR(a.position, 0.5, 1e-12);
}

TEST(SpeedSetpoint, LeaningForwardAcceleratesAndBackSlowsWithinLimits) {
  control::DriverLeanSetpoint p;
  p.gain = 10;          // m/s² per rad
  p.deadBand = 0.02;    // rad
  p.maxSpeed = 3;
  p.maxReverseSpeed = 0.5;
  p.maxAcceleration = 1.5;
  EXPECT_DOUBLE_EQ(control::leanAcceleration(p, 0.01), 0.0);
  EXPECT_NEAR(control::leanAcceleration(p, 0.07), 0.5, 1e-12);
  EXPECT_NEAR(control::leanAcceleration(p, -0.07), -0.5, 1e-12);
  EXPECT_DOUBLE_EQ(control::leanAcceleration(p, 1.0), 1.5);
  const control::SpeedSetpoint s = control::SpeedSetpoint::driverLean(p);
  control::SpeedReference r;
  for (int k = 0; k < 10000; ++k) r = s.next(r, k * 1e-3, 0.07, 1e-3);  // 10 s forward lean
  EXPECT_DOUBLE_EQ(r.speed, 3.0);                                        // capped
  for (int k = 0; k < 20000; ++k) r = s.next(r, k * 1e-3, -0.07, 1e-3);
  EXPECT_DOUBLE_EQ(r.speed, -0.5);
}

}  // namespace
}  // namespace ridersim

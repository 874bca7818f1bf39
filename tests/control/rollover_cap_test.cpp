// The product controller's roll-over cap (control/torque_allocation.h capTurningTorques, limit from
// control/yaw_loop.h) against hand calculations, and on the hand model of the yaw axis with one wheel
// alone on the ground, I_eff·r' = (b/2R)·T, sampled and held as the controller is (1 ms).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "by_side.h"
#include "control/torque_allocation.h"
#include "control/yaw_loop.h"
#include "core/side.h"

namespace ridersim {
namespace {

using testing::bySide;

// The shipped vehicle (bodies/vehicle.yaml) and the 70 kg rider's measured yaw inertia, as in
// yaw_loop_test.cpp: track 0.52 m, rolling radius 0.22 m, each wheel with its rotor 0.140 kg·m².
constexpr double kRollTrack = 0.52, kRollRadius = 0.22, kRollWheelSpin = 0.07 + 11.8 * 11.8 * 5e-4;
constexpr double kRollYawInertia = 1.944, kRollDt = 1e-3;

control::YawAxis rollAxis() {
  return {control::effectiveYawInertia(kRollYawInertia, kRollWheelSpin, kRollTrack, kRollRadius), kRollTrack,
          kRollRadius};
}

// g·(b/2)/h: the weight's moment about the outer contact against the turn's at the mass centre. For
// b = 0.52 m and h = 0.95 m, 9.81·0.26/0.95 = 2.685 m/s²; the yaw rate of that turn at 2 m/s is
// 2.685/2 = 1.342 rad/s (77°/s), either way of driving, and unbounded at rest.
TEST(RolloverCap, TheTippingAccelerationAndItsYawRateAreTheHandValues) {
  EXPECT_NEAR(control::tippingAcceleration(0.52, 0.95, 9.81), 9.81 * 0.26 / 0.95, 1e-12);
  EXPECT_DOUBLE_EQ(control::tippingAcceleration(0.52, 0, 9.81), 0);  // no height known: no limit
  EXPECT_NEAR(control::rolloverYawRate(2.685, 2.0), 1.3425, 1e-12);
  EXPECT_NEAR(control::rolloverYawRate(2.685, -2.0), 1.3425, 1e-12);
  EXPECT_TRUE(std::isinf(control::rolloverYawRate(2.685, 0.0)));
}

// Each wheel within K_r·(r_max ∓ r) in the direction its torque turns the vehicle: the right wheel
// forward and the left backward turn it toward +r. K_r = 589 N·m·s/rad, r_max = 1.2, r = 1.0 rad/s:
// 589·0.2 = 117.8 N·m toward +r, 589·2.2 = 1296 N·m toward -r.
TEST(RolloverCap, EachWheelKeepsOnlyTheTorqueThatDrivesTheYawRateTowardTheLimitAtTheBandwidth) {
  const double K = 589, rMax = 1.2;
  const int L = sideIndex(Side::Left), R = sideIndex(Side::Right);
  const std::array<double, 2> forward = control::capTurningTorques(bySide(200, 200), K, 1.0, rMax);
  EXPECT_NEAR(forward[R], K * 0.2, 1e-9);  // the right wheel turns the vehicle further: capped
  EXPECT_DOUBLE_EQ(forward[L], 200);       // the left one turns it back: untouched
  const std::array<double, 2> backward = control::capTurningTorques(bySide(-200, -200), K, 1.0, rMax);
  EXPECT_NEAR(backward[L], -K * 0.2, 1e-9);
  EXPECT_DOUBLE_EQ(backward[R], -200);
  // Turning the other way (r = -1.0) the roles swap.
  const std::array<double, 2> mirrored = control::capTurningTorques(bySide(200, 200), K, -1.0, rMax);
  EXPECT_NEAR(mirrored[L], K * 0.2, 1e-9);
  EXPECT_DOUBLE_EQ(mirrored[R], 200);
  // Past the limit the turning wheel keeps nothing, and is not reversed to turn the vehicle back.
  const std::array<double, 2> past = control::capTurningTorques(bySide(-30, 200), K, 1.5, rMax);
  EXPECT_DOUBLE_EQ(past[R], 0);
  EXPECT_DOUBLE_EQ(past[L], 0);
  // No yaw axis (K_r 0) or no limit (at rest): the torques as they were.
  EXPECT_DOUBLE_EQ(control::capTurningTorques(bySide(200, 200), 0, 1.0, rMax)[R], 200);
  const double none = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(control::capTurningTorques(bySide(200, 200), K, 1.0, none)[R], 200);
}

// One wheel alone on the ground with 200 N·m of balance torque (the 45° kerb's loaded wheel, the yaw
// loop left out: the worst case). Uncapped it turns the vehicle at (b/2R)·T/I_eff = 101 rad/s² and passes
// r_max = 1.342 rad/s (2 m/s, h = 0.95 m) within 14 ms. Capped, the rate approaches r_max by
// (1 - w_r·T) = 0.7 of the distance left per sample and never passes it, and the wheel's torque, its
// share of the balance torque, goes with it: once at the limit the wheel passes nothing that turns.
TEST(RolloverCap, OneWheelAloneTurnsTheVehicleUpToTheRolloverRateAndNoFurther) {
  const control::YawAxis axis = rollAxis();
  const double wr = 300, K = control::yawRateGain(axis, wr);
  const double rMax = control::rolloverYawRate(control::tippingAcceleration(kRollTrack, 0.95, 9.81), 2.0);
  const int R = sideIndex(Side::Right);
  double r = 0, rUncapped = 0, lastTorque = 0;
  int uncappedPast = -1;
  for (int k = 0; k < 100; ++k) {
    const std::array<double, 2> wheel = control::capTurningTorques(bySide(0, 200), K, r, rMax);
    const double r1 = r + kRollTrack / (2 * kRollRadius) * wheel[R] / axis.inertia * kRollDt;
    if (wheel[R] < 200) EXPECT_NEAR(rMax - r1, (1 - wr * kRollDt) * (rMax - r), 1e-12) << "sample " << k;
    EXPECT_LE(r1, rMax + 1e-12) << "sample " << k;
    r = r1;
    lastTorque = wheel[R];
    rUncapped += kRollTrack / (2 * kRollRadius) * 200 / axis.inertia * kRollDt;
    if (uncappedPast < 0 && rUncapped > rMax) uncappedPast = k;
  }
  EXPECT_GE(uncappedPast, 0);
  EXPECT_LT(uncappedPast, 14);
  EXPECT_NEAR(r, rMax, 1e-9);
  EXPECT_LT(lastTorque, 1e-6);
}

}  // namespace
}  // namespace ridersim

// The braking paced by the inverted pendulum (control/paced_braking.h), on scenario H's profile (hold,
// up at 1.0 m/s² to 2.5 m/s, hold, down at 1.5 m/s² to rest) and the track's 3.5 m/s² stop: the
// followed reference ends on the profile's speed and position, its speed, acceleration and position
// are consistent, and the wheels never need to run ahead of the cruise speed nor roll back in the
// quasi-static balance v_axle = v − (H/g)·ȧ (the reference taken as the centre of mass's motion), which the S-curve alone breaks by (H/g)·J.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "control/paced_braking.h"
#include "control/profile_s_curve.h"
#include "control/speed_setpoint.h"
#include "wet_patch_profile.h"

namespace ridersim {
namespace {

using control::SpeedReference;
using control::SpeedSetpoint;

using testing::wetPatchProfile;

constexpr double kProfileJerk = 3;       // the product controller's profile jerk [m/s³]
constexpr double kPace = 2;       // [1/s]
constexpr double kG = 9.81;
constexpr double kHeight = 0.977;
constexpr double kCut = 1e-3;            // where paced_braking.cpp cuts its exponentials (of the change)  // whole-vehicle COM height with the upright 70 kg rider [m]

SpeedReference at(const SpeedSetpoint& s, double t) { return s.next({}, t, 0.0, 1e-3); }

/// The quasi-static axle speed v − (H/g)·ȧ (to brake at −a the COM stands (H/g)·(−a) behind the
/// axle, so the axle runs ahead of it by the rate of that): its largest excess over the cruise speed
/// between t0 and t1, and its lowest value after tLow (a roll-back if negative).
struct AxleSpeed {
  double surge = 0, lowest = 0;
};
AxleSpeed axleSpeed(const SpeedSetpoint& s, double cruise, double t0, double t1, double tLow) {
  AxleSpeed out{-1e9, 1e9};
  const double dt = 1e-3;
  for (double t = t0; t < t1; t += dt) {
    const SpeedReference a = at(s, t), b = at(s, t + dt);
    const double axle = a.speed - kHeight / kG * (b.acceleration - a.acceleration) / dt;
    out.surge = std::max(out.surge, axle - cruise);
    if (t > tLow) out.lowest = std::min(out.lowest, axle);
  }
  return out;
}

TEST(PacedBraking, EndsOnTheProfilesSpeedAndPosition) {
  const control::ReferenceProfile p = wetPatchProfile();
  const SpeedSetpoint s = SpeedSetpoint::externalSCurve(p, kProfileJerk, kPace);
  const SpeedReference end = at(s, 25.0);
  EXPECT_NEAR(end.speed, 0.0, 1e-9);
  EXPECT_NEAR(end.acceleration, 0.0, 1e-9);
  // (the onset's exponential reaches back before t = 0 by e^{-ω·5.8} = 1e-5 of itself: left out)
  EXPECT_NEAR(end.position, p.integral(25.0), 1e-5);
  // Cruising, after the ramp up's S-curve: the profile's speed less what the onset has taken already,
  // a·∫(e^{ω(τ − c)} − ε)/(1 − ε) from its start τ₀ = c − ln(1/ε)/ω (header), τ = t − 5.3.
  const double c = (1 - kCut * std::log(1 / kCut) / (1 - kCut)) / kPace, tau = 3.6 - 5.3;
  const double taken = (std::exp(kPace * (tau - c)) - kCut) / kPace - kCut * (tau - (c - std::log(1 / kCut) / kPace));
  EXPECT_NEAR(at(s, 3.6).speed, 2.5 - 1.5 * taken / (1 - kCut), 1e-9);
}

TEST(PacedBraking, TheReleaseEndsExactlyAtRestInFiniteTime) {
  // The stop's release at 5.3 + 2.5/1.5 s; its spread ends ln(1/ε)/ω − c after it (header). From then
  // on the reference is at rest to the last bit, as an unpaced profile's is (the product law holds its
  // position only then); a moment before it still moves.
  const SpeedSetpoint s = SpeedSetpoint::externalSCurve(wetPatchProfile(), kProfileJerk, kPace);
  const double c = (1 - kCut * std::log(1 / kCut) / (1 - kCut)) / kPace;
  const double end = 5.3 + 2.5 / 1.5 + std::log(1 / kCut) / kPace - c;
  for (double t = end + 1e-6; t < end + 5; t += 0.01) {
    EXPECT_EQ(at(s, t).speed, 0.0) << t;
    EXPECT_EQ(at(s, t).acceleration, 0.0) << t;
  }
  EXPECT_GT(at(s, end - 0.05).speed, 0.0);
}

TEST(PacedBraking, TheAccelerationIsContinuous) {
  // Cut without being lowered, each exponential would jump by ε·Δb = 1.5 mm/s² at its ends, five
  // times what the reference changes in one 0.1 ms step at its steepest: the S-curve's 3 m/s³ and
  // the spread's ω·Δb/(1 − ε) = 3.003 m/s³ (at the ramp up's end the onset's start adds 0.01).
  const SpeedSetpoint s = SpeedSetpoint::externalSCurve(wetPatchProfile(), kProfileJerk, kPace);
  const double dt = 1e-4;
  double largest = 0;
  for (double t = 0; t < 12; t += dt) largest = std::max(largest, std::abs(at(s, t + dt).acceleration - at(s, t).acceleration));
  EXPECT_LT(largest, 3.05 * dt);
}

TEST(PacedBraking, SpeedAccelerationAndPositionAreConsistent) {
  const SpeedSetpoint s = SpeedSetpoint::externalSCurve(wetPatchProfile(), kProfileJerk, kPace);
  const double dt = 1e-4;
  for (double t = 0.2; t < 12; t += 0.01) {
    const SpeedReference a = at(s, t), b = at(s, t + dt);
    EXPECT_NEAR((b.position - a.position) / dt, 0.5 * (a.speed + b.speed), 1e-6) << t;
    EXPECT_NEAR((b.speed - a.speed) / dt, 0.5 * (a.acceleration + b.acceleration), 5e-3) << t;
  }
}

TEST(PacedBraking, OnlyTheBrakingCornersArePaced) {
  control::ReferenceProfile up(0.0);
  up.hold(0.5);
  up.rampAtRate(2.5, 1.0);
  up.hold(2.0);
  EXPECT_EQ(control::PacedBraking(up, kPace, 0.5).corners(), 0u);
  EXPECT_EQ(control::PacedBraking(wetPatchProfile(), kPace, 0.5).corners(), 2u);  // the stop's onset and release
  EXPECT_EQ(control::PacedBraking(wetPatchProfile(), 0.0, 0.5).corners(), 0u);
  // With no braking paced the reference is the S-curve's.
  const SpeedSetpoint paced = SpeedSetpoint::externalSCurve(up, kProfileJerk, kPace);
  const SpeedSetpoint plain = SpeedSetpoint::externalSCurve(up, kProfileJerk);
  for (double t = 0; t < 6; t += 0.1) EXPECT_DOUBLE_EQ(at(paced, t).speed, at(plain, t).speed);
}

TEST(PacedBraking, TheWheelsNeverRunAheadOfTheCruiseNorRollBack) {
  // At ω = 2 < √(g/H) = 3.17 1/s the quasi-static axle never passes the cruise speed nor falls below
  // rest; the S-curve at 3 m/s³ asks the axle to run (H/g)·J = 0.30 m/s ahead at the onset and as far
  // back at the release.
  const control::ReferenceProfile p = wetPatchProfile();
  const AxleSpeed paced = axleSpeed(SpeedSetpoint::externalSCurve(p, kProfileJerk, kPace), 2.5, 3.8, 14, 6.0);
  EXPECT_LT(paced.surge, 1e-3);
  EXPECT_GT(paced.lowest, -1e-3);
  const AxleSpeed sCurve = axleSpeed(SpeedSetpoint::externalSCurve(p, kProfileJerk), 2.5, 3.8, 14, 6.0);
  EXPECT_NEAR(sCurve.surge, kHeight / kG * kProfileJerk, 0.01);
  EXPECT_LT(sCurve.lowest, -0.25);
}

}  // namespace
}  // namespace ridersim

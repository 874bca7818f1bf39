// Traction control's spin gate (control/traction_control.h) and the balance torque shared over the
// wheels that grip (control/torque_allocation.h), against hand calculations and a hand model of one
// wheel on its tyre, sampled and held at 1 ms as the controller is.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "by_side.h"
#include "control/product_settings.h"
#include "control/torque_allocation.h"
#include "control/traction_control.h"
#include "core/side.h"

namespace ridersim {
namespace {

using testing::bySide;

constexpr double kSampleTime = 1e-3;
// The shipped vehicle (bodies/vehicle.yaml): wheel radius 0.22 m, each wheel with its rotor through the
// 11.8 gear 0.07 + 11.8²·5e-4 = 0.140 kg·m²; the rubber tyre's slip damping 1.5·mu_s/v_mus per newton
// of load (mu_s 0.95, v_mus 0.13 m/s; vehicle/tire_law.h).
constexpr double kWheelRadius = 0.22, kWheelSpinInertia = 0.07 + 11.8 * 11.8 * 5e-4, kDampingPerLoad = 1.5 * 0.95 / 0.13;

// The vehicle's speed under the hand model's wheel: below the slip ratio's floor (2.8 m/s as shipped), so
// the slip gate's thresholds are the slip velocities 0.15 and 0.35 m/s.
constexpr double kVehicleSpeed = 1.0;

control::TractionLimits defaultLimits() {
  const control::ProductControllerSettings s;
  return {s.slipRatioOnset, s.slipRatioLimit, s.slipRatioFloor, s.spinAcceleration};
}

// kappa = slip / max(|v|, v_floor): against the speed either way, against the floor near rest.
TEST(TractionControl, TheSlipRatioIsTheSlipOverTheSpeedOrTheFloor) {
  EXPECT_DOUBLE_EQ(control::slipRatio(0.3, 3, 1.5), 0.1);
  EXPECT_DOUBLE_EQ(control::slipRatio(0.3, -3, 1.5), 0.1);
  EXPECT_DOUBLE_EQ(control::slipRatio(0.15, 0.2, 1.5), 0.1);
  EXPECT_DOUBLE_EQ(control::slipRatio(-0.15, 0, 1.5), -0.1);
}

// The shipped thresholds: up to the 2.8 m/s floor (the type-approval track's speeds) they are the slip
// velocities traction control used before it read the slip ratio (onset 0.15, limit 0.35 m/s; share 1/2
// at 0.25); at the motors' 4 m/s they have grown with the speed to 0.214 and 0.5 m/s.
TEST(TractionControl, TheShippedThresholdsAreSlipVelocitiesUpToTheFloorAndSlipRatiosAbove) {
  const control::TractionLimits l = defaultLimits();
  for (double v : {0.0, 1.0, 2.2, 2.8, -2.8}) {
    EXPECT_NEAR(control::tractionShare(l, 0.15, v, 0, 1), 1.0, 1e-12) << v;
    EXPECT_NEAR(control::tractionShare(l, 0.25, v, 0, 1), 0.5, 1e-12) << v;
    EXPECT_NEAR(control::tractionShare(l, 0.35, v, 0, 1), 0.0, 1e-12) << v;
  }
  EXPECT_NEAR(control::tractionShare(l, 0.15 / 2.8 * 4, 4, 0, 1), 1.0, 1e-12);
  EXPECT_NEAR(control::tractionShare(l, 0.5 * (0.15 + 0.35) / 2.8 * 4, 4, 0, 1), 0.5, 1e-12);
  EXPECT_NEAR(control::tractionShare(l, 0.5, 4, 0, 1), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(control::tractionShare(l, 0.5, 4, 0, -1), 1.0);  // slipping against its torque: braked
}

// Why the slip ratio: a brush tyre (the shipped `brush` set: C_kappa/F_z = 15, mu 0.95) passes a share f
// of its friction at the slip ratio kappa = phi·3·mu/(C_kappa/F_z), phi = 1 - (1 - f)^(1/3) (the steady
// brush curve, vehicle/tire_brush.h), whatever the speed: its slip velocity kappa·V grows with speed. On
// thresholds kappa 0.1 and 0.233 over a 1.5 m/s floor (the variant measured on the track), at 60 % of its
// friction (kappa 0.050) it keeps its whole share at 1.7, 2.8 and 4 m/s (against the slip velocities
// 0.15/0.35 m/s it was cut at 4 m/s: 0.200 m/s, share 0.75); at 95 % (kappa 0.120, nearly sliding at 0.19)
// it is cut alike at every speed above the floor, to (0.233 - 0.120)/0.133 = 0.85.
TEST(TractionControl, ABrushTyresShareAtAGivenShareOfItsFrictionDoesNotDependOnSpeed) {
  const control::TractionLimits l{0.1, 0.35 / 1.5, 1.5, 6};
  const double kappaAtFull = 3 * 0.95 / 15;
  auto kappaAt = [&](double f) { return (1 - std::cbrt(1 - f)) * kappaAtFull; };
  ASSERT_NEAR(kappaAt(0.6), 0.0500, 1e-4);
  ASSERT_NEAR(kappaAt(0.95), 0.1200, 1e-4);
  for (double v : {1.7, 2.8, 4.0}) {
    EXPECT_DOUBLE_EQ(control::tractionShare(l, kappaAt(0.6) * v, v, 0, 1), 1.0) << v;
    EXPECT_NEAR(control::tractionShare(l, kappaAt(0.95) * v, v, 0, 1), (0.35 / 1.5 - kappaAt(0.95)) / (0.35 / 1.5 - 0.1),
                1e-12) << v;
  }
  EXPECT_NEAR(control::tractionShare(l, kappaAt(0.95) * 2.8, 2.8, 0, 1), 0.85, 0.005);
  const control::TractionLimits bySlipVelocity{0.15, 0.35, 1.0, l.spinAcceleration};  // the thresholds before
  EXPECT_NEAR(control::tractionShare(bySlipVelocity, kappaAt(0.6) * 4.0, 0, 0, 1), 0.75, 0.005);
}

// The low-pass is first order and exact for a reading held over the sample: a step of 80 m/s² reads
// 80·(1 - exp(-n·T_s/tau)) after n samples, and 0 s of filter is the sample's own value.
TEST(TractionControl, TheSpinGatesFilterIsAFirstOrderLowPass) {
  const double tau = 0.01;
  double a = 0;
  for (int n = 1; n <= 5; ++n) {
    a = control::filteredSpinAcceleration(a, 80, tau, kSampleTime);
    EXPECT_NEAR(a, 80 * (1 - std::exp(-n * kSampleTime / tau)), 1e-12) << n;
  }
  EXPECT_DOUBLE_EQ(control::filteredSpinAcceleration(5, 80, 0, kSampleTime), 80);
}

/// One wheel driven by traction control alone: at each sample its share of `demand` [N·m] from the spin
/// gate (filtered over `filter` [s]) and the slip against a vehicle rolling steadily, then the wheel over
/// the sample on a linear tyre of slip damping c [N·s/m] under `load` [N] (0: in the air):
/// J·omega' = T - R·c·s, s = R·omega - v, so s relaxes to T/(R·c) at J/(R²·c) (0.55 ms at 480 N), solved
/// exactly over the held sample. Returns the torque of each of `samples` samples.
/// With `freeWheelShare` > 0 the spin gate's limit is at least that share of R·|T|/J_w under the last
/// sample's torque T (spinAccelerationLimit).
std::vector<double> driveOneWheel(double load, double demand, double filter, int samples, double freeWheelShare = 0) {
  control::TractionLimits limits = defaultLimits();
  const double fixedLimit = limits.spinAcceleration;
  const double c = kDampingPerLoad * load;
  double slip = 0, acceleration = 0, reading = 0, last = 0;
  std::vector<double> torque;
  for (int k = 0; k < samples; ++k) {
    reading = control::filteredSpinAcceleration(reading, acceleration, filter, kSampleTime);
    limits.spinAcceleration =
        control::spinAccelerationLimit(fixedLimit, freeWheelShare, last, kWheelSpinInertia, kWheelRadius);
    const double T = control::tractionShare(limits, slip, kVehicleSpeed, reading, 1.0) * demand;
    last = T;
    torque.push_back(T);
    const double before = slip;
    if (c > 0) {
      const double steady = T / (kWheelRadius * c), relax = kWheelSpinInertia / (kWheelRadius * kWheelRadius * c);
      slip = steady + (slip - steady) * std::exp(-kSampleTime / relax);
    } else {
      slip += kWheelRadius * T / kWheelSpinInertia * kSampleTime;
    }
    acceleration = (slip - before) / kSampleTime;  // relative to the vehicle, which rolls on steadily
  }
  return torque;
}

// The chatter the 45° kerb showed, on the hand model: a loaded wheel (its static 480 N) asked 80 N·m at
// once. Its tyre passes the step by slipping T/(R·c) = 80/(0.22·5262) = 0.069 m/s more within the sample
// (0.84 of it: 1 - exp(-1/0.55)), which one sample reads as 58 m/s², past the 6 m/s² gate: cut; the next
// sample it slows as fast, and gets it back. Read through one sample (filter 0) the wheel gets 80 and 0
// N·m in turn, half its torque; through a 20 ms filter (`spin_filter_s` 0.02; 0 by default), the whole
// 80 N·m from the third sample on, on any load from the static one up.
// In the air (no load) the wheel spins up at R·T/J_w = 126 m/s²: through the filter the gate reads
// 126·(1 - exp(-1/20)) = 6.1 m/s² after the first sample and cuts the drive (the slip gate alone would
// wait until 0.15 m/s: two samples), and the torque it keeps is a few per cent of the demand.
TEST(TractionControl, TheSpinGateDoesNotReadALoadedTyresSlipStepAsSpinButCutsAWheelInTheAir) {
  const double demand = 80, filter = 0.02;
  const std::vector<double> raw = driveOneWheel(480, demand, 0, 40);
  for (int k = 20; k < 40; k += 2) {
    EXPECT_NEAR(raw[k], demand, 1e-9) << k;
    EXPECT_NEAR(raw[k + 1], 0, 1e-9) << k;
  }
  for (double load : {480.0, 960.0, 1900.0}) {
    const std::vector<double> filtered = driveOneWheel(load, demand, filter, 40);
    for (int k = 2; k < 40; ++k) EXPECT_NEAR(filtered[k], demand, 0.05 * demand) << load << " N, sample " << k;
  }
  const std::vector<double> air = driveOneWheel(0, demand, filter, 40);
  EXPECT_DOUBLE_EQ(air[0], demand);
  EXPECT_LT(air[1], 0.05 * demand);
  double mean = 0;
  for (int k = 10; k < 40; ++k) mean += air[k] / 30;
  EXPECT_LT(mean, 0.05 * demand);
}

// The limit raised to a share of a free wheel's acceleration (`spin_free_wheel_share`): R·|T|/J_w =
// 0.22·80/0.140 = 126 m/s² under the 80 N·m just given. In the air the wheel reads all of it and is cut
// at any share up to a half. A loaded tyre's slip step reads (J_w/(R²·c·T_s))·(1 - exp(-T_s·R²·c/J_w))
// of it: 0.46 at the static 480 N, 0.27 at 960 N, 0.14 at 1900 N (an impact's loads); so at a share of
// 0.5 (limit 63 m/s², the share falling from 31.5) the wheel at twice its static load or more keeps
// the whole 80 N·m from the sample after the step on, where the fixed 6 m/s² gave it every other one,
// and at the static load it keeps more than the fixed gate's half on average. In the air a cut wheel's
// limit falls back to 6 m/s² with its torque, so it is given the demand again every other sample until
// its slip (0.35 m/s) cuts it for good: like the fixed gate, the slip gate ends the spin-up.
TEST(TractionControl, ALimitAtAShareOfAFreeWheelsAccelerationKeepsALoadedWheelDrivenAndCutsOneInTheAir) {
  const double demand = 80;
  EXPECT_DOUBLE_EQ(control::spinAccelerationLimit(6, 0, demand, kWheelSpinInertia, kWheelRadius), 6);
  EXPECT_NEAR(control::spinAccelerationLimit(6, 0.5, -demand, kWheelSpinInertia, kWheelRadius),
              0.5 * kWheelRadius * demand / kWheelSpinInertia, 1e-12);
  EXPECT_DOUBLE_EQ(control::spinAccelerationLimit(6, 0.5, 1.0, kWheelSpinInertia, kWheelRadius), 6);
  const auto mean = [](const std::vector<double>& t, int from) {
    double sum = 0;
    for (std::size_t k = from; k < t.size(); ++k) sum += t[k];
    return sum / static_cast<double>(t.size() - from);
  };
  for (double load : {960.0, 1900.0}) {
    const std::vector<double> loaded = driveOneWheel(load, demand, 0, 40, 0.5);
    EXPECT_GT(loaded[1], 0.9 * demand) << load << " N";  // the step's own sample: 0.93 of it at 960 N
    for (int k = 2; k < 40; ++k) EXPECT_NEAR(loaded[k], demand, 1e-9) << load << " N, sample " << k;
    EXPECT_NEAR(mean(driveOneWheel(load, demand, 0, 40), 20), 0.5 * demand, 0.05 * demand) << load << " N, fixed";
  }
  EXPECT_GT(mean(driveOneWheel(480, demand, 0, 40, 0.5), 20), 0.6 * demand);
  for (double share : {0.25, 0.5}) {
    const std::vector<double> air = driveOneWheel(0, demand, 0, 40, share);
    EXPECT_DOUBLE_EQ(air[0], demand);
    EXPECT_LT(mean(air, 10), 0.05 * demand) << share;
  }
}

// Balance over the wheels that grip: the worse wheel keeps s_w·T_w, the better one s_b·T_b plus
// (s_b - s_w)·T_w; the sum is the balance torque as far as the better wheel grips.
TEST(TorqueAllocation, TheWheelThatGripsTakesTheBalanceTorqueTheOtherCannotPass) {
  const double tauMax = 240.7;
  const int L = sideIndex(Side::Left), R = sideIndex(Side::Right);
  // C = 200, dC = -100: left 150, right 50.
  const std::array<double, 2> split = control::allocateWheelTorques(200, -100, tauMax);
  ASSERT_DOUBLE_EQ(split[L], 150);
  ASSERT_DOUBLE_EQ(split[R], 50);
  // Both grip: the split as it is.
  const std::array<double, 2> both = control::allocateOverGrip(split, {1.0, 1.0}, tauMax);
  EXPECT_DOUBLE_EQ(both[L], 150);
  EXPECT_DOUBLE_EQ(both[R], 50);
  // The left wheel in the air (share 0): the right one carries the whole 200 N·m (the differential is
  // given up); cut by its own share it would have kept 50 and the vehicle lost three quarters of C.
  const std::array<double, 2> air = bySide(0, 1);
  const std::array<double, 2> one = control::allocateOverGrip(split, air, tauMax);
  EXPECT_DOUBLE_EQ(one[L], 0);
  EXPECT_DOUBLE_EQ(one[R], 200);
  // Both cut alike (0.5): traction control's cut stands, 75 and 25.
  const std::array<double, 2> alike = control::allocateOverGrip(split, {0.5, 0.5}, tauMax);
  EXPECT_DOUBLE_EQ(alike[L], 75);
  EXPECT_DOUBLE_EQ(alike[R], 25);
  // The left at 0.4, the right at 0.9: left 0.4·150 = 60; right 0.9·50 + 0.5·150 = 120; the sum 180 is
  // 0.9 of C, as far as the right wheel grips.
  const std::array<double, 2> p = control::allocateOverGrip(split, bySide(0.4, 0.9), tauMax);
  EXPECT_NEAR(p[L], 60, 1e-12);
  EXPECT_NEAR(p[R], 120, 1e-12);
  // Past one motor's limit the wheel that grips stops at it: C = 400 with the left in the air.
  const std::array<double, 2> big =
      control::allocateOverGrip(control::allocateWheelTorques(400, 0, tauMax), air, tauMax);
  EXPECT_DOUBLE_EQ(big[R], tauMax);
  EXPECT_DOUBLE_EQ(big[L], 0);
}

}  // namespace
}  // namespace ridersim

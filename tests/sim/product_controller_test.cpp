// The product controller (control/product_law.h) in closed loop on scenario G's 3 cm kerb at 2.2 m/s,
// the safety detector off (its relative detector reads the kerb's impact as a crouch and brakes):
// the paper's law spins the unloaded wheels up and falls (issue 25); the product controller climbs the
// kerb with the wheels' slip held below 0.5 m/s on the ground and below 0.3 m/s from 0.1 s after a
// landing.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "sim/shipped_run.h"
#include "outputs/single_run.h"
#include "scenario/scenario_loader.h"
#include "sim/run_status.h"
#include "sim_test_support.h"

namespace ridersim {
namespace {

using test::CsvTable;

struct KerbRun {
  sim::RunStatus status;
  double slipOnGround = 0;    ///< the largest |slip| with both wheels loaded [m/s]
  double slipAfterLanding = 0;  ///< the same from 0.1 s after the last landing [m/s]
};

KerbRun kerbAt22(const std::string& mode) {
  const test::ShippedRun run = test::runShipped(
      "G-kerb-3cm",
      {{"controller.mode", mode},
       {"safety.enabled", "false"},
       {"setpoint.speed", "[{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 2.2, rate_m_per_s2: 1.0}}]"},
       {"duration_s", "6"}},
      "product_kerb_" + mode);
  const outputs::RunResult& r = run.result;
  const CsvTable t(run.folder + "/timeseries.csv");
  const std::vector<double> time = t.column("time_s"), loadL = t.column("tire_load_left_N"),
                            loadR = t.column("tire_load_right_N"), slipL = t.column("wheel_slip_left_m_s"),
                            slipR = t.column("wheel_slip_right_m_s");
  KerbRun k{r.status};
  double landing = -1;
  bool airborne = false;
  for (std::size_t i = 0; i < time.size(); ++i) {
    const bool air = std::min(loadL[i], loadR[i]) < 1.0;  // a wheel off the ground
    if (airborne && !air) landing = time[i];
    airborne = air;
    if (air) continue;
    const double slip = std::max(std::abs(slipL[i]), std::abs(slipR[i]));
    k.slipOnGround = std::max(k.slipOnGround, slip);
    if (landing >= 0 && time[i] >= landing + 0.1) k.slipAfterLanding = std::max(k.slipAfterLanding, slip);
  }
  return k;
}

TEST(ProductController, ClimbsTheKerbThePapersLawFallsOn) {
  EXPECT_EQ(kerbAt22("paper").status, sim::RunStatus::Fell);
  const KerbRun product = kerbAt22("product");
  EXPECT_EQ(product.status, sim::RunStatus::Complete);
  EXPECT_LT(product.slipOnGround, 0.5);
  EXPECT_LT(product.slipAfterLanding, 0.3);
}

/// The pothole's 45° exit at 2.2 m/s (70 kg): the rim stops the wheels (2.2 to 0.9 m/s in 50 ms), they
/// bounce off it, and the chassis lands pitched 12° forward; catching it drives the vehicle to 3.5 m/s,
/// far ahead of its set-point. With `max_speed_error_m_per_s` the speed error at 0 (linear feedback
/// on all of it) the law asks for the lean that brakes the whole 1.9 m/s error within its bandwidth:
/// it pushes forward to lean back and runs to 3.75 m/s, next to the drive's top speed (3.9 m/s), where
/// it could push no more. Saturated at 0.5 m/s it brakes as from a 0.5 m/s step and stays 0.5 m/s
/// below (3.22 m/s). (With the spin gate's fixed limit alone, `spin_free_wheel_share` 0, the linear law
/// reached the top speed and the chassis fell back past the 20° pitch limit.)
struct PotholeExit {
  sim::RunStatus status;
  bool passed = false;
  double topSpeed = 0;      ///< [m/s]
  double latePitch = 0;     ///< the largest |pitch| from 0.5 s after the exit's impact to the end [deg]
};

PotholeExit potholeAt22(const std::string& maxSpeedError) {
  const test::ShippedRun run = test::runShipped(
      "homologation/pothole-5cm",
      {{"controller.product.max_speed_error_m_per_s", maxSpeedError},
       {"setpoint.speed", "[{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 2.2, rate_m_per_s2: 1.0}}]"},
       {"duration_s", "7"}},
      "product_pothole_" + maxSpeedError);
  PotholeExit e{run.result.status};
  e.passed = run.result.summary["homologation"]["passed"].get<bool>();
  const CsvTable t(run.folder + "/timeseries.csv");
  const std::vector<double> time = t.column("time_s"), speed = t.column("speed_m_s"), pitch = t.column("pitch_deg"),
                            x = t.column("x_m");
  double impact = -1;  // the exit rim: the speed falls by more than 0.5 m/s within 50 ms past x = 4.5 m
  for (std::size_t i = 10; i < time.size(); ++i) {
    e.topSpeed = std::max(e.topSpeed, speed[i]);
    if (impact < 0 && x[i] > 4.5 && speed[i - 10] - speed[i] > 0.5) impact = time[i];
    if (impact >= 0 && time[i] > impact + 0.5) e.latePitch = std::max(e.latePitch, std::abs(pitch[i]));
  }
  EXPECT_GT(impact, 0) << "no exit impact found";
  return e;
}

TEST(ProductController, BrakesAVehicleThrownAheadOfItsSetPointAsFromASmallStep) {
  if (test::kSanitized) GTEST_SKIP() << "whole runs: Release stage";
  const PotholeExit linear = potholeAt22("0");
  EXPECT_GT(linear.topSpeed, 3.6);  // near the drive's top speed, R·(rated motor speed)/N = 3.9 m/s
  const PotholeExit saturated = potholeAt22("0.5");
  EXPECT_EQ(saturated.status, sim::RunStatus::Complete);
  EXPECT_TRUE(saturated.passed);
  EXPECT_LT(saturated.topSpeed, 3.4);
  EXPECT_GT(linear.topSpeed - saturated.topSpeed, 0.3);
  // Once it is caught, the vehicle brakes leaning back less than the safety detector's 15°.
  EXPECT_LT(saturated.latePitch, 15.0);
}

/// Scenario D under the product controller with the travel part saturated at `maxSpeedError` [m/s].
nlohmann::json crouchUnderProduct(const std::string& maxSpeedError) {
  const test::ShippedRun run = test::runShipped(
      "D-panic-crouch-safety",
      {{"controller.mode", "product"}, {"controller.product.max_speed_error_m_per_s", maxSpeedError}},
      "product_crouch_" + maxSpeedError);
  EXPECT_EQ(run.result.status, sim::RunStatus::Complete);
  return run.result.summary["safety"];
}

TEST(ProductController, SaturatedItBrakesTheCrouchLeaningLessAndTheStopHolds) {
  if (test::kSanitized) GTEST_SKIP() << "whole runs: Release stage";
  const nlohmann::json linear = crouchUnderProduct("0"), saturated = crouchUnderProduct("0.5"),
                       tight = crouchUnderProduct("0.25");
  // The detector does not see the controller: the same trigger.
  EXPECT_EQ(saturated["trigger_time_s"], linear["trigger_time_s"]);
  // The braking's onset asks the chassis to lean back less (measured 9.8° linear, 8.2° at 0.5 m/s,
  // 4.3° at 0.25 m/s) and stops a little further on (2.07, 2.27, 3.52 m): the same 1 m/s² braking,
  // its onset spread.
  const double pitch0 = linear["max_abs_pitch_while_braking_deg"], pitch5 = saturated["max_abs_pitch_while_braking_deg"];
  EXPECT_LT(pitch5, pitch0 - 1.0);
  EXPECT_LT(tight["max_abs_pitch_while_braking_deg"].get<double>(), pitch5);
  const double stop0 = linear["distance_to_final_rest_m"], stop5 = saturated["distance_to_final_rest_m"];
  EXPECT_GT(stop5, stop0);
  EXPECT_LT(stop5, 1.15 * stop0);
  // The stop holds: the position reference is moved while the travel part is saturated, so that no
  // position error winds up to roll the vehicle back after it (held still instead, at 0.25 m/s the
  // vehicle rolled back 48.6 cm; moved, 2.1 cm).
  EXPECT_LT(saturated["first_rest"]["max_distance_m"].get<double>(), 0.02);
  EXPECT_LT(tight["first_rest"]["max_distance_m"].get<double>(), 0.03);
}

/// The shipped 90° kerb (70 kg, 2.2 m/s) with the base's-jolt gate at `verticalGate` [m/s²] (0: off), the
/// detectors reading the raw platform force.
nlohmann::json kerbSummary(const std::string& verticalGate) {
  const test::ShippedRun run = test::runShipped(
      "homologation/kerb-3cm-90deg",
      {{"controller.product.obstacle_vertical_acceleration_m_per_s2", verticalGate},
       {"controller.product.detector_base_compensation", "false"}},
      "product_kerb_gate_" + verticalGate);
  EXPECT_EQ(run.result.status, sim::RunStatus::Complete);
  return run.result.summary;
}

// The wheels roll onto the kerb's corner without slipping (under 0.002 m/s), so no wheel opens the
// obstacle gate, but the platform force jumps 1200 N within 10 ms, past the crouch detector's 150 N:
// the base's vertical acceleration (16 m/s²; D's crouch moves it by 0.6 m/s² at most) opens it, and
// the vehicle rides on instead of braking to a stop at the kerb on a false alarm. D's crouch is
// detected and braked at the same samples with the gate as without it. Measured on the raw platform
// force: read less the base's acceleration, as shipped, the kerb's impact still passes 150 N (320 N
// with the gate off: the rider's legs do not follow the base rigidly within the impact's 10 ms),
// which is why the gate stays.
TEST(ProductController, TheBasesJoltOpensTheObstacleGateSoAKerbIsNotACrouchButACrouchStillIs) {
  if (test::kSanitized) GTEST_SKIP() << "whole runs: Release stage";
  const nlohmann::json ungated = kerbSummary("0"), gated = kerbSummary("3");
  EXPECT_EQ(ungated["safety"]["trigger_event"], "safety_trigger_platform_force");
  EXPECT_TRUE(ungated["safety"].contains("braking_start_time_s"));
  EXPECT_FALSE(gated["safety"]["triggered"].get<bool>());
  EXPECT_FALSE(gated["safety"].contains("braking_start_time_s"));
  EXPECT_TRUE(gated["safety"]["panic_detectors"]["absolute"]["would_fire"].get<bool>());  // tripped, held
  EXPECT_TRUE(gated["homologation"]["passed"].get<bool>());
  const auto crouch = [](const std::string& verticalGate) {
    return test::runShipped("D-panic-crouch-safety",
                            {{"controller.mode", "product"},
                             {"controller.product.obstacle_vertical_acceleration_m_per_s2", verticalGate},
                             {"controller.product.detector_base_compensation", "false"},
                             {"duration_s", "13"}},
                            "product_crouch_gate_" + verticalGate)
        .result.summary["safety"];
  };
  const nlohmann::json without = crouch("0"), with = crouch("3");
  ASSERT_TRUE(with["triggered"].get<bool>());
  EXPECT_EQ(with["trigger_time_s"], without["trigger_time_s"]);
  EXPECT_EQ(with["braking_start_time_s"], without["braking_start_time_s"]);
}

// The kerb climbed from standstill by a 100 kg rider (0.5 m/s): the base rises at 1-1.7 m/s², below
// the jolt gate's 3 m/s², and the platform force carries the rider up with it, past the crouch
// detector's 150 N (measured: 231 N; it braked the vehicle to a stop on top). Read less
// (F_static/g)·a_z the rise is under a third of the threshold (measured: 48 N) and nothing trips. D's
// crouch under the product controller is caught within 5 ms of the raw force's trip (measured: 1 ms
// later), with the same peak rise within 1 %.
TEST(ProductController, TheBasesOwnAccelerationIsNotReadAsACrouchOnAKerbFromStandstill) {
  if (test::kSanitized) GTEST_SKIP() << "whole runs: Release stage";
  const auto kerb = [](const std::string& compensated) {
    return test::runShipped("homologation/kerb-3cm-standstill",
                            {{"subject.mass_kg", "100"}, {"controller.product.detector_base_compensation", compensated}},
                            "product_kerb_standstill_" + compensated)
        .result.summary;
  };
  const nlohmann::json raw = kerb("false"), read = kerb("true");
  EXPECT_TRUE(raw["safety"]["triggered"].get<bool>());
  EXPECT_FALSE(read["safety"]["triggered"].get<bool>());
  EXPECT_LT(read["safety"]["panic_detectors"]["absolute"]["peak_N"].get<double>(), 150.0 / 3);
  EXPECT_TRUE(read["homologation"]["passed"].get<bool>());
  const auto crouch = [](const std::string& compensated) {
    return test::runShipped("D-panic-crouch-safety",
                            {{"controller.mode", "product"},
                             {"controller.product.detector_base_compensation", compensated},
                             {"duration_s", "13"}},
                            "product_crouch_compensated_" + compensated)
        .result.summary["safety"];
  };
  const nlohmann::json rawCrouch = crouch("false"), readCrouch = crouch("true");
  ASSERT_TRUE(readCrouch["triggered"].get<bool>());
  EXPECT_NEAR(readCrouch["trigger_time_s"].get<double>(), rawCrouch["trigger_time_s"].get<double>(), 0.005);
  EXPECT_NEAR(readCrouch["peak_platform_force_rise_N"].get<double>(), rawCrouch["peak_platform_force_rise_N"].get<double>(),
              0.01 * rawCrouch["peak_platform_force_rise_N"].get<double>());
}

}  // namespace
}  // namespace ridersim

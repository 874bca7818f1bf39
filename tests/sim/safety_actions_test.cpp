// The safety actions beyond brake-to-stop, closed loop: tilt-back over a speed limit, which must hold a
// rider who keeps leaning forward near the limit by moving the pitch the controller holds (not by
// capping the set-point), and the controlled shutdown of a vehicle fault, which must come to rest
// within its time, hold, and only then switch the motors off.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "../support/prepared_run.h"
#include "control/balance_controller.h"
#include "sim/run_traces.h"
#include "sim_test_support.h"

namespace ridersim {
namespace {

/// A column of a recorded table.
std::vector<double> columnOf(const sim::Table& t, const std::string& name) {
  const auto it = std::find(t.columns.begin(), t.columns.end(), name);
  EXPECT_NE(it, t.columns.end()) << name;
  std::vector<double> out;
  if (it == t.columns.end()) return out;
  const auto k = static_cast<std::size_t>(it - t.columns.begin());
  for (const auto& row : t.rows) out.push_back(row[k]);
  return out;
}

struct Traced {
  sim::SimulatedRun result;
  sim::RunTraces traces;
};

std::unique_ptr<Traced> simulateTraced(sim::PreparedRun& run) {
  auto out = std::make_unique<Traced>();
  sim::SimulateOptions options;
  options.observer = &out->traces;
  out->result = sim::simulateRun(run, options);
  return out;
}

TEST(TiltBack, HoldsARiderWhoKeepsLeaningWithinTenPercentOfTheLimit) {
  if (test::kSanitized) GTEST_SKIP() << "two closed-loop runs of the segmented driver: the Release stage runs them";
  // The rider leans forward from 1 s and keeps leaning; the driver's set-point would take the vehicle
  // to its own 3 m/s limit. Tilt-back at 1.5 m/s (20°/(m/s), at most 8°).
  const double limit = 1.5;
  auto limited = test::prepareShipped("tilt-back-speed-limit");
  auto run = simulateTraced(*limited);
  ASSERT_EQ(run->result.status, sim::RunStatus::Complete) << run->result.message;
  const auto time = columnOf(run->traces.timeseries, "time_s");
  const auto speed = columnOf(run->traces.timeseries, "speed_m_s");
  const auto tilt = columnOf(run->traces.timeseries, "pitch_reference_deg");
  const auto mode = columnOf(run->traces.timeseries, "mode");

  const control::RunEvent* tilted = limited->log->first(RunEventKind::SpeedLimitTiltBack);
  ASSERT_NE(tilted, nullptr);
  // The speed from the first tilt on, and over the last 4 s, while the rider still leans.
  double highest = 0, lowestLate = 1e9, highestLate = 0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] >= tilted->time) highest = std::max(highest, speed[i]);
    if (time[i] >= time.back() - 4) {
      lowestLate = std::min(lowestLate, speed[i]);
      highestLate = std::max(highestLate, speed[i]);
    }
    EXPECT_EQ(mode[i], 0) << "no safety mode brakes: the limiter rides on, at " << time[i] << " s";
  }
  EXPECT_LE(highest, 1.1 * limit);
  EXPECT_GE(lowestLate, 0.9 * limit);
  EXPECT_LE(highestLate, 1.1 * limit);
  // It is the tilt that holds the rider: the platform's reference is tilted back by about as much as
  // the rider's lean pitches the chassis (about -1.6° in scenario C), within the 8° bound.
  EXPECT_LT(*std::min_element(tilt.begin(), tilt.end()), -1.0);
  EXPECT_GE(*std::min_element(tilt.begin(), tilt.end()), -8.0 - 1e-9);
  const nlohmann::json& s = run->result.summary["safety"]["tilt_back"];
  EXPECT_TRUE(s["tilted"].get<bool>());
  EXPECT_NEAR(s["max_speed_since_first_tilt_m_per_s"].get<double>(), highest, 0.02);

  // Without the limiter the same lean goes well past it (the comparison that shows the limiter acts).
  auto free = test::prepareShipped("tilt-back-speed-limit", {{"safety.tilt_back.enabled", "false"}});
  const sim::SimulatedRun unlimited = sim::simulateRun(*free, {});
  ASSERT_EQ(unlimited.status, sim::RunStatus::Complete) << unlimited.message;
  EXPECT_GT(unlimited.summary["final"]["speed_m_s"].get<double>(), 1.5 * limit);
  EXPECT_EQ(free->log->first(RunEventKind::SpeedLimitTiltBack), nullptr);
}

TEST(ControlledShutdown, TheDecelerationBringsTheProfileToRestExactlyAtTheDeadline) {
  // Both branches of decelerationToStopWithin: a deadline longer than the release (the whole release
  // fits) and a shorter one (the release is cut to 2·v/a), each checked against brakingProfile.
  const double release = 3, amax = 1;
  for (const double v0 : {0.5, 1.8, -1.2}) {
    for (const double deadline : {2.0, 4.0, 8.0}) {
      const double a = control::decelerationToStopWithin(v0, deadline, release, amax);
      const control::BrakingProfile p = control::brakingProfile(v0, a, release, 1e9);
      if (a < amax) EXPECT_NEAR(p.duration, deadline, 1e-12) << v0 << " m/s within " << deadline << " s";
      else EXPECT_GE(p.duration, deadline - 1e-12);  // capped: as fast as allowed, later than asked
      EXPECT_NEAR(p.lost, std::abs(v0), 1e-12);
    }
  }
  // Too short a time: never harder than the safety deceleration (and later than asked).
  EXPECT_DOUBLE_EQ(control::decelerationToStopWithin(3.0, 1.0, release, amax), amax);
  // No deadline: the safety deceleration.
  EXPECT_DOUBLE_EQ(control::decelerationToStopWithin(1.0, std::numeric_limits<double>::infinity(), release, amax), amax);
}

TEST(ControlledShutdown, AFaultBringsTheVehicleToRestWithinItsTimeThenSwitchesTheMotorsOff) {
  if (test::kSanitized) GTEST_SKIP() << "an 8 s closed-loop run: the Release stage runs it";
  // Scenario A (rigid driver): the reference ramps from 1 s at 1 m/s² towards 1.8 m/s; a fault at
  // 3.5 s finds it at 1.8 m/s (reached at 2.8 s). To rest within 4 s, the braking planned to end
  // 0.5 s earlier (the vehicle comes to rest a little after its reference), with the 3 s release:
  // a = v/(T - release/2) = 1.8/(3.5 - 1.5) = 0.9 m/s², gentler than the 1 m/s² safety braking; held
  // 1 s at rest; then the motors off.
  const double fault = 3.5, within = 4, margin = 0.5, hold = 1;
  auto run = test::prepareShipped("A-setpoint-still-driver",
                                  {{"duration_s", "8.8"},
                                   {"safety.fault", "{time_s: 3.5, action: controlled_shutdown, stop_within_s: 4, "
                                                    "hold_at_rest_s: 1, rest_margin_s: 0.5}"}});
  const sim::SimulatedRun result = sim::simulateRun(*run, {});
  ASSERT_EQ(result.status, sim::RunStatus::Complete) << result.message;
  const control::RunEvent* raised = run->log->first(RunEventKind::VehicleFault);
  ASSERT_NE(raised, nullptr);
  EXPECT_NEAR(raised->time, fault, 1e-9);
  const control::RunEvent* stopped = run->log->first(RunEventKind::Stopped);
  ASSERT_NE(stopped, nullptr);
  // At rest after the planned profile (which starts one sample after the fault) and within the time,
  // not before the profile: the deceleration was chosen for the time, not the safety maximum (which
  // would be at rest 1.8 + 1.5 = 3.3 s after the fault).
  EXPECT_GE(stopped->time, fault + within - margin);
  EXPECT_LE(stopped->time, fault + within);
  const control::RunEvent* off = run->log->first(RunEventKind::PoweredOff);
  ASSERT_NE(off, nullptr);
  EXPECT_NEAR(off->time - stopped->time, hold, 1.5e-3);
  const nlohmann::json& s = result.summary["safety"];
  EXPECT_TRUE(s["triggered"].get<bool>());
  EXPECT_EQ(s["trigger_event"], "vehicle_fault");
  EXPECT_TRUE(s["fault"]["at_rest_within_time"].get<bool>()) << s.dump(1);
  EXPECT_NEAR(s["fault"]["powered_off_time_s"].get<double>(), off->time, 1e-12);
  // Held at rest until then (the stop monitor's check spans the hold).
  EXPECT_LT(s["max_distance_from_stop_m"].get<double>(), 0.05) << s.dump(1);
}

}  // namespace
}  // namespace ridersim

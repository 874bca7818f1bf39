// The product controller's yaw loop (control/yaw_loop.h) in closed loop on the type-approval track's
// 3 cm kerb at 45° (scenarios/homologation/kerb-3cm-45deg.yaml, a 100 kg rider, 2.22 m/s; the 70 kg rider
// fails it by slip, scenarios/homologation/README.md). The left wheel meets
// the kerb first: its impact lifts the right wheel, and while one wheel carries the vehicle the
// balance torque on it turns the vehicle. With the paper's yaw gain (120 N·m·s/rad, no heading
// hold, src/control/README.md "The yaw loop") the vehicle turned at up to 80°/s, rolled over its
// outer wheel and was shut down by the pitch limit; the designed loop holds the heading through the
// kerb and brings the yaw rate back.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/run_status.h"
#include "sim/shipped_run.h"
#include "sim_test_support.h"

namespace ridersim {
namespace {

using test::CsvTable;

TEST(YawLoopKerb, The45DegreeKerbIsClimbedOnTheHeadingItWasMetOn) {
  const test::ShippedRun run =
      test::runShipped("homologation/kerb-3cm-45deg", {{"duration_s", "6"}, {"subject.mass_kg", "100"}}, "yaw_kerb_45");
  EXPECT_EQ(run.result.status, sim::RunStatus::Complete);
  const nlohmann::json& verdict = run.result.summary["homologation"];
  EXPECT_FALSE(verdict["fell"].get<bool>());
  EXPECT_FALSE(verdict["pitch_limit_shutdown"].get<bool>());

  const CsvTable t(run.folder + "/timeseries.csv");
  const std::vector<double> time = t.column("time_s"), yaw = t.column("yaw_deg"), rate = t.column("yaw_rate_deg_s"),
                            roll = t.column("roll_deg"), loadL = t.column("tire_load_left_N");
  // The first impact: the left wheel's load jumps past twice its static share.
  std::size_t impact = 0;
  while (impact < time.size() && loadL[impact] < 2 * loadL[0]) ++impact;
  ASSERT_LT(impact, time.size());
  double worstYaw = 0, worstRoll = 0, lateRate = 0;
  for (std::size_t i = impact; i < time.size(); ++i) {
    worstYaw = std::max(worstYaw, std::abs(yaw[i]));
    worstRoll = std::max(worstRoll, std::abs(roll[i]));
    if (time[i] > time[impact] + 1.0) lateRate = std::max(lateRate, std::abs(rate[i]));
  }
  // The kerb turns the vehicle by a few degrees (measured 3.7°), and the heading hold takes it back: the
  // vehicle leaves on the heading it met the kerb on (0.2° at 6 s), upright (3.5°; the kerb itself rolls
  // it 3.3°, 3 cm under one wheel of a 0.52 m track), the yaw rate below 3°/s from 1 s after the impact.
  // The paper's yaw gain (bandwidth_per_s=50.8: K_r = 120 N·m·s/rad; heading_bandwidth_per_s=0): 124°
  // at 6 s, rolled over (180°), 191°/s.
  EXPECT_LT(worstYaw, 10.0);
  EXPECT_LT(std::abs(yaw.back()), 3.0);
  EXPECT_LT(worstRoll, 8.0);
  EXPECT_LT(lateRate, 15.0);
}

}  // namespace
}  // namespace ridersim

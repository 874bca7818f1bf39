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

}  // namespace
}  // namespace ridersim

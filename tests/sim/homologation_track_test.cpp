// The type-approval track study (scenarios/studies/homologation-track.yaml) asks for each element at
// 1.7, 2.2 and 2.8 m/s, the annex's 8 ± 2 km/h. A row's verdict is only the annex's if the vehicle
// meets the element at that speed: the product controller overshoots a speed ramp's end by about
// 0.35 m/s, and a 1 m/s² ramp to 2.8 m/s ends just before the elements at x = 4 m, so the 2.8 m/s
// row met them at 3.16 m/s (11.4 km/h). Each distinct approach of the study is run on its own
// element's scenario up to the element and read with the axle 0.3 m before it (the wheel first touches
// a 3 cm kerb with the axle 0.11 m before it).

#include <gtest/gtest.h>

#include <cstddef>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "core/paths.h"
#include "outputs/single_run.h"
#include "scenario/scenario_loader.h"
#include "sim_test_support.h"
#include "study/study_loader.h"
#include "study/study_plan.h"

namespace ridersim {
namespace {

using test::CsvTable;

constexpr double kElementX = 4.0;   // every element's start in bodies/grounds/homologation-*.yaml [m]
constexpr double kReadX = 3.7;      // the axle here: a 0.22 m wheel touches a 3 cm kerb from 3.89 m [m]

/// The speed [m/s] at which the axle passes `x` [m], interpolated between the recorded samples.
double speedAt(const CsvTable& t, double x) {
  const std::vector<double> position = t.column("x_m"), speed = t.column("speed_m_s");
  for (std::size_t i = 1; i < position.size(); ++i)
    if (position[i] >= x) {
      const double f = (x - position[i - 1]) / (position[i] - position[i - 1]);
      return speed[i - 1] + f * (speed[i] - speed[i - 1]);
    }
  ADD_FAILURE() << "the vehicle never reached x = " << x << " m";
  return 0;
}

TEST(HomologationTrack, EveryRowMeetsItsElementWithinTwoPercentOfItsSpeed) {
  if (test::kSanitized) GTEST_SKIP() << "whole runs: Release stage";
  const study::StudyPlan plan =
      study::planStudy(study::loadStudy(dataPath("scenarios/studies/homologation-track.yaml")));
  // One run per distinct approach (speed profile), each on the element of the first case that has it.
  std::map<std::string, const study::PlannedRun*> approaches;
  for (const study::PlannedRun& run : plan.runs)
    for (const scenario::ScenarioOverride& o : run.overrides)
      if (o.key == "setpoint.speed") approaches.emplace(o.value, &run);
  ASSERT_EQ(approaches.size(), 3u) << "the study's three approach speeds";
  for (const auto& [profile, run] : approaches) {
    std::smatch m;
    ASSERT_TRUE(std::regex_search(profile, m, std::regex(R"(to_m_per_s: ([0-9.]+))"))) << profile;
    const double target = std::stod(m[1]);
    std::vector<scenario::ScenarioOverride> overrides = run->overrides;
    overrides.push_back({"subject.mass_kg", "70"});
    overrides.push_back({"duration_s", "4.0"});
    overrides.push_back({"outputs.plots", "false"});
    overrides.push_back({"outputs.snapshots", "{times_s: [], every_s: 0}"});
    overrides.push_back({"outputs.contact_forces", "false"});
    const scenario::Scenario sc = scenario::loadScenario(run->scenarioFile, overrides).scenario;
    outputs::RunOptions options;
    options.outputFolder = test::freshFolder("homologation_track_approach_" + std::to_string(run->index));
    outputs::runScenario(sc, options);
    const double v = speedAt(CsvTable(options.outputFolder + "/timeseries.csv"), kReadX);
    EXPECT_NEAR(v, target, 0.02 * target) << profile << ": met at " << v << " m/s, " << kElementX - kReadX
                                          << " m before the element";
  }
}

}  // namespace
}  // namespace ridersim

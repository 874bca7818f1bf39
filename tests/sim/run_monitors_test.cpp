// The run's monitors (sim/run_monitor.h): the run keeps them in one list, in the order Simbody calls
// them, and composing its results asks each for its section, so a monitor added to that list reaches
// summary.json with nothing else written for it.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../support/prepared_run.h"
#include "sim/disturbance_monitor.h"
#include "sim/grade_monitor.h"
#include "sim/homologation_monitor.h"
#include "sim/ground_monitor.h"
#include "sim/run_results.h"
#include "sim/run_stages.h"
#include "sim/safety_monitor.h"
#include "sim/stop_monitor.h"

namespace ridersim {
namespace {

/// What kind of monitor each entry of the run's list is.
std::vector<std::string> kindsOf(const sim::PreparedRun& run) {
  std::vector<std::string> kinds;
  for (const sim::RunMonitor* m : run.monitors) {
    if (dynamic_cast<const sim::SafetyMonitor*>(m)) kinds.push_back("safety");
    else if (dynamic_cast<const sim::StopMonitor*>(m)) kinds.push_back("stop");
    else if (dynamic_cast<const sim::GroundMonitor*>(m)) kinds.push_back("ground");
    else if (dynamic_cast<const sim::GradeMonitor*>(m)) kinds.push_back("grade");
    else if (dynamic_cast<const sim::DisturbanceMonitor*>(m)) kinds.push_back("disturbance");
    else if (dynamic_cast<const sim::HomologationMonitor*>(m)) kinds.push_back("homologation");
    else kinds.push_back("other");
  }
  return kinds;
}

TEST(RunMonitors, AreListedInTheOrderTheyWereRegistered) {
  EXPECT_EQ(kindsOf(*test::prepareShipped("A-setpoint-still-driver")), (std::vector<std::string>{"safety", "stop"}));
  // Only the runs that need them get the ground's and the disturbances' monitors; a kerb is a ground
  // that is not flat, whose grades and wheel flights are watched too (the flights by the homologation
  // monitor, which gives a verdict only when asked: a flat ground with one gets it too).
  EXPECT_EQ(kindsOf(*test::prepareShipped("G-kerb-3cm")),
            (std::vector<std::string>{"safety", "stop", "ground", "grade", "homologation"}));
  EXPECT_EQ(kindsOf(*test::prepareShipped("homologation/braking-3.5mps2")),
            (std::vector<std::string>{"safety", "stop", "homologation"}));
  EXPECT_EQ(kindsOf(*test::prepareShipped("I-push-standstill")),
            (std::vector<std::string>{"safety", "stop", "disturbance"}));
}

/// A monitor that watched nothing and writes a warning: what any monitor's section goes through.
class NoteMonitor : public sim::RunMonitor {
 public:
  void writeResults(sim::RunResults& results, const sim::PreparedRun& run, sim::RunStatus status) const override {
    results.warnings.push_back(run.scenario.name + " ended " + std::string(nameOf(status)));
  }
};

TEST(RunMonitors, AMonitorInTheListWritesItsSectionIntoTheSummary) {
  auto run = test::prepareShipped("A-setpoint-still-driver", {{"duration_s", "0.05"}});
  const NoteMonitor note;
  run->monitors.push_back(&note);
  const nlohmann::json summary = sim::simulateRun(*run, {}).summary;
  ASSERT_FALSE(summary["warnings"].empty());
  EXPECT_EQ(summary["warnings"].back(), run->scenario.name + " ended complete");
}

}  // namespace
}  // namespace ridersim

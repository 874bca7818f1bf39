#pragma once
// A shipped scenario run whole, as `ridersim run` would, with overrides and no pictures at given times
// (no plots, no timed snapshots), into a fresh folder: for tests that read its tables back.

#include <string>
#include <vector>

#include "core/paths.h"
#include "outputs/single_run.h"
#include "scenario/scenario_loader.h"
#include "sim/sim_test_support.h"

namespace ridersim::test {

struct ShippedRun {
  outputs::RunResult result;
  std::string folder;  ///< the run's folder (fresh, named after the tag)
};

/// scenarios/`name`.yaml with `overrides`, into freshFolder(`tag`).
inline ShippedRun runShipped(const std::string& name, std::vector<scenario::ScenarioOverride> overrides,
                             const std::string& tag) {
  overrides.push_back({"outputs.plots", "false"});
  overrides.push_back({"outputs.snapshots.times_s", "[]"});
  const scenario::Scenario sc = scenario::loadScenario(dataPath("scenarios/" + name + ".yaml"), overrides).scenario;
  outputs::RunOptions options;
  options.outputFolder = freshFolder(tag);
  return {outputs::runScenario(sc, options), options.outputFolder};
}

}  // namespace ridersim::test

#pragma once
// Shared by the unit tests of a run's event handlers (tests/control, tests/sim): a shipped scenario
// prepared exactly as `ridersim run` prepares it (the model, the gains designed on it, the handlers),
// and a way to put its vehicle into a chosen state (vehicle_pose.h), so that a handler can be called
// directly on a state whose sensor readings the test knows by construction.
//
// Why a prepared run and not a bare Rig: the handlers under test are then the ones a run uses, with
// the settings prepareRun() derives from the scenario (gains, rolling radius, braking deceleration),
// and the controller memory lives in the model's forces as it does in a run. Scenario A (rigid driver)
// is the cheapest model: no loops, a few bodies, prepared in a fraction of a second.

#include <memory>
#include <string>
#include <vector>

#include "core/paths.h"
#include "core/simbody.h"
#include "sim/run_stages.h"
#include "scenario/scenario_loader.h"
#include "vehicle_pose.h"

namespace ridersim::test {

/// The shipped scenario `scenarios/<name>.yaml`, with `overrides` (as `--set`), prepared for one run.
inline std::unique_ptr<sim::PreparedRun> prepareShipped(const std::string& name,
                                                   const std::vector<scenario::ScenarioOverride>& overrides = {}) {
  return sim::prepareRun(scenario::loadScenario(dataPath("scenarios/" + name + ".yaml"), overrides).scenario);
}

}  // namespace ridersim::test

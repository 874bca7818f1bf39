#pragma once
// Reads and validates a scenario file (see scenario.h and scenarios/README.md, "Scenario files").

#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "scenario/scenario.h"

namespace ridersim::scenario {

struct LoadedScenario {
  Scenario scenario;
  std::vector<Diagnostic> warnings;
};

/// Parses "key=value"; throws InputError naming `--set` if there is no '=' or no key.
ScenarioOverride parseOverride(const std::string& text);

/// Loads `file`, applies the overrides, and validates everything (every error of the file at once).
LoadedScenario loadScenario(const std::string& file, const std::vector<ScenarioOverride>& overrides = {});
LoadedScenario parseScenario(const std::string& text, const std::string& name,
                             const std::vector<ScenarioOverride>& overrides = {});

}  // namespace ridersim::scenario

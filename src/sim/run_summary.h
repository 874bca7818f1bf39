#pragma once
// summary.json of a run: what it was (scenario, subject, model, gains), how it ended, its events and
// peaks, and how fast it ran. Built by the simulation stage, completed by the writer with its files.
// Its sections and their keys are declared once, in sim/run_results.h.

#include <nlohmann/json.hpp>

#include "sim/run_results.h"
#include "sim/run_stages.h"

namespace ridersim::sim {

/// The results of a simulated run, from its monitors and subsystems. `wall` is the whole run's wall
/// time so far [s].
RunResults resultsOf(const PreparedRun& run, const SimulatedRun& result, double wall, const SimTK::Integrator& integ);

/// summary.json of a simulated run: resultsOf() as JSON.
nlohmann::json summaryOf(const PreparedRun& run, const SimulatedRun& result, double wall,
                         const SimTK::Integrator& integ);

}  // namespace ridersim::sim

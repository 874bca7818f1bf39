#pragma once
// A single run: the scenario's three stages (sim/run_stages.h, outputs/write_run.h) in one call, writing the outputs of the
// run into one folder (timeseries.csv, joint_loads.csv, events.csv, joint_angles.mot, pictures,
// summary.json last).

#include <atomic>
#include <string>

#include <nlohmann/json.hpp>

#include "outputs/write_run.h"
#include "sim/run_stages.h"
#include "scenario/scenario.h"

namespace ridersim::outputs {

struct RunOptions {
  std::string outputFolder;                       ///< created if needed; a previous run is removed
  const std::atomic<bool>* interrupt = nullptr;   ///< set (by a signal handler) to stop the run early
  double chunk = 0.05;                            ///< [s] simulated between checks of `interrupt`
  PhaseListener onPhase;                          ///< told "simulating", "writing", "drawing" as each starts
  ProgressListener onProgress;                    ///< told how far the simulation and the film have come
};

struct RunResult {
  sim::RunStatus status = sim::RunStatus::Complete;
  double endTime = 0;          ///< simulated time reached [s]
  std::string message;
  nlohmann::json summary;      ///< what summary.json holds
};

/// Runs the scenario. Bad input throws InputError (nothing is simulated, a previous run in the folder
/// is untouched), and so does a folder another process holds; a run that fails ends with its status,
/// keeping the outputs up to that point. A signal (`interrupt`) stops it in any phase: while the model
/// is built (nothing is written), simulated or drawn (status "interrupted").
RunResult runScenario(const scenario::Scenario& scenario, const RunOptions& options);

}  // namespace ridersim::outputs

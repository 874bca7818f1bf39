#pragma once
// A run in three calls, each one stage of the pipeline (scenario -> model -> simulation -> outputs):
//
//   std::unique_ptr<PreparedRun> run = prepareRun(scenario);        // the model and its handlers
//   RunTraces traces;                                               // or no observer: peaks only
//   SimulatedRun result = simulateRun(*run, {.observer = &traces});  // in memory, no file
//   RunFolder folder("out/D");                                       // locked: one run per folder
//   writeRun(*run, result, traces, folder);                          // staged, then switched in
//
// The first two are the simulation, here; writeRun() (outputs/write_run.h) is the stage above the
// pictures it draws. A single run (outputs/single_run.h) makes the three calls in this order; a study
// (study/) makes the first two for each of its runs and keeps only the summary, writing a folder on
// request.

#include <array>
#include <atomic>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/progress.h"
#include "control/balance_controller_handler.h"
#include "control/controller_design.h"
#include "control/controller_memory.h"
#include "control/event_log.h"
#include "model/integrator_settings.h"
#include "model/planar_lumping.h"
#include "sim/fault_monitor.h"
#include "sim/gain_source.h"
#include "sim/model_builder.h"
#include "sim/recorder.h"
#include "sim/run_monitor.h"
#include "sim/run_status.h"
#include "sim/run_traces.h"
#include "scenario/scenario.h"

namespace ridersim::sim {

/// The gains a run uses and where they come from.
struct GainChoice {
  std::array<double, 4> used{};
  std::array<double, 4> designed{};
  GainSource source = GainSource::Design;
  control::ControllerDesign design;
  /// A rider who steps off: the design on the vehicle alone, same poles (control/balance_controller.h,
  /// the riderless mode); empty otherwise.
  std::optional<control::ControllerDesign> riderless;
};

/// A scenario turned into its model, with the controller designed on it and every event handler in
/// place, ready to be simulated once. Not copyable: the handlers hold references into it.
struct PreparedRun {
  scenario::Scenario scenario;
  BuiltModel model;
  std::optional<control::ControllerMemory> memory;  ///< the controller's state variables, in the model's forces
  control::PlanarParameters planar;                 ///< the linearized model the gains are designed on
  GainChoice gains;
  double staticPlatformForce = 0;          ///< standing, before any motor torque [N]
  double stiffestRate = 0;                 ///< [1/s], for the automatic step
  control::BalanceControllerSettings controllerSettings;
  model::IntegratorSettings integration;
  std::shared_ptr<control::EventLog> log = std::make_shared<control::EventLog>();
  control::BalanceController* controller = nullptr; ///< owned by the system
  Recorder* recorder = nullptr;            ///< owned by the system
  RunFault fault;                          ///< written by the fault monitor: how the run ends
  /// The monitors, in registration order, owned by the system; each writes its section of the results.
  std::vector<const RunMonitor*> monitors;
  double totalMass = 0;                    ///< vehicle, driver and payloads [kg]
  double prepareWallTime = 0;              ///< [s] loading the files and building the model
  bool simulated = false;                  ///< simulateRun() has consumed the starting state

  PreparedRun() = default;
  PreparedRun(const PreparedRun&) = delete;
  PreparedRun& operator=(const PreparedRun&) = delete;
};

/// Builds the scenario's model, designs its controller and adds the handlers. Throws InputError for
/// bad input; writes nothing.
std::unique_ptr<PreparedRun> prepareRun(const scenario::Scenario& scenario);

struct SimulateOptions {
  const std::atomic<bool>* interrupt = nullptr;  ///< set (by a signal handler) to stop the run early
  double chunk = 0.05;                           ///< [s] simulated between checks of `interrupt`
  RecordingObserver* observer = nullptr;         ///< receives every recorded sample; null: peaks only
  ProgressListener onProgress;                   ///< told ("simulating", t, duration) after each chunk
};

/// What a simulation gives back, in memory.
struct SimulatedRun {
  RunStatus status = RunStatus::Complete;
  double endTime = 0;     ///< simulated time reached [s]
  std::string message;
  /// What summary.json holds, but for the lists of files and pictures that writeRun() adds.
  nlohmann::json summary;
};

/// Simulates a prepared run, once (the handlers keep the first run's state: a second call throws
/// std::logic_error). A run that fails ends with its status; it never throws for a failure of the
/// simulation itself.
SimulatedRun simulateRun(PreparedRun& run, const SimulateOptions& options);

}  // namespace ridersim::sim

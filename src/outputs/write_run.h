#pragma once
// The third stage of a run (sim/run_stages.h): its folder written from what the simulation gave back
// and the traces it recorded. Above the simulation and the pictures (pictures/), which it draws.

#include <atomic>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/progress.h"
#include "report/run_folder.h"
#include "sim/run_stages.h"
#include "sim/run_status.h"
#include "sim/run_traces.h"

namespace ridersim::outputs {

/// Told the name of each phase of a run as it starts ("simulating", "writing", "drawing"), e.g. to show
/// progress; may be empty.
using PhaseListener = std::function<void(const char* phase)>;

/// What writing a run's folder gives back: the run's final status (a complete simulation whose
/// pictures were interrupted, or whose files could not be written, ends "interrupted" or "io_error")
/// and the summary as written.
struct WrittenRun {
  sim::RunStatus status = sim::RunStatus::Complete;
  std::string message;
  nlohmann::json summary;
};

/// Writes the run into `folder` (held and locked by the caller): timeseries.csv, joint_loads.csv,
/// states.csv, joint_angles.mot, events.csv, then (unless interrupted) snapshots, plots, the film and
/// report.html, and summary.json last; then switches them in (report/run_folder.h), replacing the
/// previous run. `onProgress` is told how far the film's frames have come. `traces` are the run's (simulated with them as the observer). Once `interrupt` (may be
/// null) is set, no further picture is drawn and the run ends "interrupted". A write that fails stops
/// the writing; the run ends "io_error" with a summary that names the file, if the summary itself can
/// still be written (otherwise IoError is thrown and the previous run stays as it was).
WrittenRun writeRun(const sim::PreparedRun& run, const sim::SimulatedRun& result, const sim::RunTraces& traces,
                    report::RunFolder& folder, const std::atomic<bool>* interrupt = nullptr,
                    const PhaseListener& onPhase = {}, const ProgressListener& onProgress = {});

}  // namespace ridersim::outputs

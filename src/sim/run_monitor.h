#pragma once
// RunMonitor: an event handler that watches a run and writes what it saw into the run's results
// (sim/run_results.h). The run keeps its monitors in one list (PreparedRun::monitors, in the order
// they were registered with Simbody); composing the results asks each to fill its section. A new
// monitor is its header, its source and the one line in sim/prepare_run.cpp that adds it.

namespace ridersim::sim {

struct PreparedRun;
struct RunResults;
enum class RunStatus;

class RunMonitor {
 public:
  virtual ~RunMonitor() = default;
  /// Writes its section of `results`, of `run` ended `status`; the sections the run composes itself
  /// (sim/run_summary.cpp) are already there.
  virtual void writeResults(RunResults& results, const PreparedRun& run, RunStatus status) const = 0;
};

}  // namespace ridersim::sim

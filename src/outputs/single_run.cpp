#include "outputs/single_run.h"

#include "core/interrupt.h"
#include "report/run_folder.h"

namespace ridersim::outputs {

RunResult runScenario(const scenario::Scenario& sc, const RunOptions& options) {
  const std::unique_ptr<sim::PreparedRun> run = sim::prepareRun(sc);
  RunResult result;
  if (interrupted(options.interrupt)) {  // stopped while loading: nothing to write, nothing touched
    result.status = sim::RunStatus::Interrupted;
    result.message = "interrupted by a signal while the model was built";
    return result;
  }
  // Locked before the simulation (a second run into the folder stops at once), replaced only after
  // it: bad input and a failed simulation's predecessor both leave a previous run untouched until
  // there is a new one to switch in.
  report::RunFolder folder(options.outputFolder, "--out");
  sim::RunTraces traces;
  sim::SimulateOptions simulate;
  simulate.interrupt = options.interrupt;
  simulate.chunk = options.chunk;
  simulate.observer = &traces;
  simulate.onProgress = options.onProgress;
  if (options.onPhase) options.onPhase("simulating");
  const sim::SimulatedRun simulated = sim::simulateRun(*run, simulate);
  const WrittenRun written = writeRun(*run, simulated, traces, folder, options.interrupt, options.onPhase, options.onProgress);
  result.status = written.status;
  result.endTime = simulated.endTime;
  result.message = written.message;
  result.summary = written.summary;
  return result;
}

}  // namespace ridersim::outputs

#include "sim/run_stages.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "sim/run_summary.h"

namespace ridersim::sim {

namespace {

/// The end of the chunk that starts at `t`, on a controller sample, computed as Simbody computes its
/// periodic event times (count·period): an end a rounding error away from a sample costs a needless
/// tiny step. A chunk shorter than half a sample is not rounded (no progress otherwise).
double chunkEnd(double t, double chunk, double period) {
  const double next = static_cast<double>(std::llround((t + chunk) / period)) * period;
  return next > t ? next : t + chunk;
}

}  // namespace

SimulatedRun simulateRun(PreparedRun& run, const SimulateOptions& options) {
  if (run.simulated) throw std::logic_error("simulateRun: a prepared run is simulated once");
  run.simulated = true;
  const auto start = std::chrono::steady_clock::now();
  const scenario::Scenario& sc = run.scenario;
  model::Rig& rig = *run.model.rig;
  run.recorder->observe(options.observer);
  SimTK::State state = rig.restingState(sc.setpoint.initialSpeed);
  run.model.driver->prepareInitialState(state);
  run.controller->sample(state);  // the first command, at t = 0
  run.recorder->record(state);

  const std::unique_ptr<SimTK::Integrator> integ = model::makeIntegrator(rig.system(), run.integration);
  SimTK::TimeStepper stepper(rig.system(), *integ);
  stepper.initialize(state);
  SimulatedRun result;
  const double duration = sc.simulation.duration, period = run.controllerSettings.period();
  while (integ->getTime() < duration - 1e-12) {
    if (options.interrupt && options.interrupt->load()) {
      result.status = RunStatus::Interrupted;
      result.message = "interrupted by a signal";
      break;
    }
    try {
      stepper.stepTo(std::min(chunkEnd(integ->getTime(), options.chunk, period), duration));
    } catch (const std::exception& e) {
      result.status = RunStatus::IntegratorFailed;
      result.message = std::string("the integrator failed: ") + e.what();
      break;
    }
    if (options.onProgress) options.onProgress("simulating", integ->getTime(), duration);
    if (run.fault.happened) {
      result.status = run.fault.kind == RunEventKind::Fell ? RunStatus::Fell : RunStatus::Diverged;
      result.message = run.fault.message;
      run.log->add({run.fault.time, run.fault.kind, 0.0, run.fault.message});
      break;
    }
    if (integ->isSimulationOver() && integ->getTerminationReason() != SimTK::Integrator::ReachedFinalTime &&
        integ->getTime() < duration - 1e-12) {
      result.status = RunStatus::IntegratorFailed;
      result.message = "the integrator stopped: " +
                       SimTK::Integrator::getTerminationReasonString(integ->getTerminationReason());
      break;
    }
  }
  result.endTime = integ->getTime();
  if (result.status != RunStatus::IntegratorFailed) run.recorder->record(integ->getState());
  const double wall = run.prepareWallTime + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.summary = summaryOf(run, result, wall, *integ);
  return result;
}

}  // namespace ridersim::sim

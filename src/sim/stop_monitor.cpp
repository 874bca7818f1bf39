#include "sim/stop_monitor.h"

#include <algorithm>

#include "sim/run_results.h"
#include "sim/run_stages.h"

namespace ridersim::sim {

namespace {
SimTK::Vec3 onGround(const SimTK::Vec3& p) { return {p[0], 0, p[2]}; }
}  // namespace

StopMonitor::StopMonitor(const model::Rig& rig, const control::ControllerMemory& memory, double period, double holdWindow,
                         double stopSpeed)
    : SimTK::PeriodicEventHandler(period), rig_(rig), memory_(memory), holdWindow_(holdWindow), stopSpeed_(stopSpeed) {}

void StopMonitor::writeResults(RunResults& results, const PreparedRun& run, RunStatus) const {
  const scenario::SafetySpec& spec = run.scenario.safety;
  if (record_.braking)
    results.safety.stop = stopResultOf(record_, spec.brakingDeceleration, spec.holdCheckTime, spec.holdTolerance);
  // A scripted controlled shutdown is judged by when the vehicle came to rest after the fault.
  if (!results.safety.fault || !results.safety.fault->shutdown || !record_.stopped) return;
  ShutdownResult& shutdown = *results.safety.fault->shutdown;
  const double toRest = record_.stopTime - spec.fault.time;
  shutdown.atRest = AtRest{toRest, toRest <= spec.fault.stopWithin + 1e-6};
}

void StopMonitor::observe(const SimTK::State& s) const {
  rig_.system().realize(s, SimTK::Stage::Position);
  const control::ControllerMode mode = memory_.mode(s);
  // Once at rest the vehicle is followed whatever the mode: after a drive cut (Shutdown) the hold
  // asks whether the unpowered vehicle stays where it stopped.
  if (mode != control::ControllerMode::Braking && mode != control::ControllerMode::Stopped && !record_.stopped) return;
  const SimTK::MobilizedBody& chassis = rig_.vehicle().chassis();
  const SimTK::Vec3 p = onGround(chassis.getBodyOriginLocation(s));
  StopRecord& r = record_;
  if (!r.braking) {
    r.braking = true;
    r.brakingStartTime = s.getTime();
    r.brakingStart = p;
    const SimTK::Vec3 x = onGround(chassis.getBodyRotation(s).x());
    if (x.norm() > 0) r.brakingHeading = x / x.norm();
  }
  const double progress = ~(p - r.brakingStart) * r.brakingHeading;
  r.furthest = std::max(r.furthest, progress);
  r.rollBack = r.furthest - progress;
  if (mode == control::ControllerMode::Stopped && !r.stopped) {
    r.stopped = true;
    r.stopTime = s.getTime();
    r.stopPoint = p;
    r.stoppingDistance = (p - r.brakingStart).norm();
    const SimTK::Vec3 x = onGround(chassis.getBodyRotation(s).x());
    if (x.norm() > 0) r.heading = x / x.norm();
  }
  observeRest(s, p);
  r.last = p;
  r.restDistance = (p - r.brakingStart).norm();
  if (!r.stopped) return;
  const double away = (p - r.stopPoint).norm();
  r.maxExcursion = std::max(r.maxExcursion, away);
  if (s.getTime() - r.stopTime <= holdWindow_ + 1e-9) r.maxExcursionInWindow = std::max(r.maxExcursionInWindow, away);
  r.observedAfterStop = s.getTime() - r.stopTime;
}

void StopMonitor::observeRest(const SimTK::State& s, const SimTK::Vec3& p) const {
  StopRecord& r = record_;
  if (!r.rested) {
    rig_.system().realize(s, SimTK::Stage::Velocity);
    if (onGround(rig_.vehicle().chassis().getBodyOriginVelocity(s)).norm() >= stopSpeed_) return;
    r.rested = true;
    r.firstRestTime = s.getTime();
    r.firstRestPoint = p;
  }
  r.maxFromFirstRest = std::max(r.maxFromFirstRest, (p - r.firstRestPoint).norm());
  r.maxBehindFirstRest = std::max(r.maxBehindFirstRest, -(~(p - r.firstRestPoint) * r.brakingHeading));
}

void StopMonitor::handleEvent(SimTK::State& state, SimTK::Real, bool&) const { observe(state); }

StopResult stopResultOf(const StopRecord& r, double deceleration, double holdCheck, double holdTolerance) {
  StopResult out{r.brakingStartTime, deceleration, r.stopped, r.restDistance, r.furthest, r.rollBack, {}};
  if (r.stopped)
    out.hold = StopHold{r.stopTime, r.stoppingDistance, r.maxExcursion, holdCheck, holdTolerance, r.observedAfterStop,
                        r.maxExcursionInWindow,
                        r.observedAfterStop >= holdCheck - 1e-9 && r.maxExcursionInWindow <= holdTolerance};
  if (r.rested) out.firstRest = FirstRest{r.firstRestTime, r.maxFromFirstRest, r.maxBehindFirstRest};
  return out;
}

}  // namespace ridersim::sim

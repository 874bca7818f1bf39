#pragma once
// FaultMonitor: ends a run that can no longer mean anything, at the controller's sample times: the
// vehicle has fallen (|pitch| beyond the fall limit, or the chassis touching the ground) or the state
// is no longer finite. It records why and when; the runner reports it as the run's status.

#include <string>

#include "core/run_event_kind.h"
#include "core/simbody.h"
#include "model/rig.h"

namespace ridersim::sim {

struct RunFault {
  bool happened = false;
  RunEventKind kind = RunEventKind::Fell;  ///< Fell or Diverged: its event, and the run's status
  double time = 0;      ///< [s]
  std::string message;
};

class FaultMonitor : public SimTK::PeriodicEventHandler {
 public:
  FaultMonitor(const model::Rig& rig, double period, double fallPitch, RunFault& fault);
  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;
  /// The fault at `state`, if any (realized to Stage::Velocity).
  RunFault check(const SimTK::State& state) const;

 private:
  const model::Rig& rig_;
  double fallPitch_;
  RunFault& fault_;
};

}  // namespace ridersim::sim

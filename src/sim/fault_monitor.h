#pragma once
// FaultMonitor: ends a run that can no longer mean anything, at the controller's sample times. Two
// kinds, told apart because they mean opposite things to a user: the vehicle has *fallen* (|pitch| or
// |roll| beyond its fall limit, or the chassis touching the ground, at physical speeds: a finding about the
// vehicle), or the simulation has *diverged* (a state no longer finite, or a body moving faster than
// any force of this model can drive it: a failure of the numerics, whose outputs mean nothing). It
// records why and when; the runner reports it as the run's status.

#include <string>
#include <utility>
#include <vector>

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

/// Where a run stops meaning anything.
struct FaultLimits {
  double fallPitch = 0;      ///< |pitch| at which the vehicle has fallen [rad]
  double fallRoll = 0;       ///< |roll| at which it has fallen sideways, over a wheel [rad]
  /// Speed of a body's mass centre in Ground beyond which the run has diverged [m/s]
  /// (scenario key simulation.diverged_speed_m_per_s: why its default is out of physical reach there).
  double divergedSpeed = 0;
};

class FaultMonitor : public SimTK::PeriodicEventHandler {
 public:
  /// `bodyNames` (model/body_names.h, by MobilizedBodyIndex) name the body in a divergence's message.
  FaultMonitor(const model::Rig& rig, double period, FaultLimits limits, RunFault& fault,
               std::vector<std::string> bodyNames = {});
  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;
  /// The fault at `state`, if any (realized to Stage::Velocity). Divergence is checked first: a
  /// diverged state also pitches past any limit, and must not read as a fall.
  RunFault check(const SimTK::State& state) const;

  /// The fastest body's mass-centre speed in Ground [m/s] and its index (realized to Velocity).
  std::pair<double, SimTK::MobilizedBodyIndex> fastestBody(const SimTK::State& state) const;

 private:
  const model::Rig& rig_;
  FaultLimits limits_;
  RunFault& fault_;
  std::vector<std::string> bodyNames_;
};

}  // namespace ridersim::sim

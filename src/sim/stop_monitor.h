#pragma once
// StopMonitor: where a braked vehicle came to rest and whether it stayed there, at the controller's
// samples, from the ground truth (the axle midpoint on the ground), for the summary.
//
// One source for the stop: the controller enters Stopped (and logs `stopped`) at the sample where the
// braked vehicle's measured speed falls below the stop speed; this monitor, registered after the
// controller, sees that mode at the same sample, so summary.json's stop time is the event's time.
// After the stop it keeps the largest distance from the stop point (in the first `holdWindow` seconds
// and over the rest of the run) and the last position. From the braking start it keeps the furthest
// progress along the heading then: the roll-back is how far the last position is behind it (a braked
// vehicle that leans back must move its wheels back under itself to stand up: README "A real stop").

#include "control/controller_memory.h"
#include "core/simbody.h"
#include "model/rig.h"

namespace ridersim {

struct StopRecord {
  bool braking = false;
  double brakingStartTime = 0;     ///< [s] first sample in the safety state
  SimTK::Vec3 brakingStart{0};     ///< axle midpoint on the ground [m]
  bool stopped = false;
  double stopTime = 0;             ///< [s]
  SimTK::Vec3 stopPoint{0};        ///< [m]
  SimTK::Vec3 heading{1, 0, 0};    ///< forward on the ground at the stop
  double stoppingDistance = 0;     ///< braking start to the stop point [m]
  double maxExcursionInWindow = 0; ///< largest distance from the stop point within holdWindow of the stop [m]
  double maxExcursion = 0;         ///< ... over the rest of the run [m]
  double observedAfterStop = 0;    ///< [s] simulated after the stop
  SimTK::Vec3 last{0};             ///< the last sample's position [m]
  double restDistance = 0;         ///< braking start to the last position [m]
  SimTK::Vec3 brakingHeading{1, 0, 0};  ///< forward on the ground at the braking start
  double furthest = 0;             ///< the furthest progress along brakingHeading since the braking start [m]
  /// How far back from its furthest point the vehicle is at the last sample, along brakingHeading
  /// (>= 0): the roll-back while the vehicle stands up again at the end of braking and after [m].
  double rollBack = 0;
};

class StopMonitor : public SimTK::PeriodicEventHandler {
 public:
  StopMonitor(const Rig& rig, const ControllerMemory& memory, double period, double holdWindow, StopRecord& record);
  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;
  /// Takes the sample `state` (realized to Position at least).
  void observe(const SimTK::State& state) const;

 private:
  const Rig& rig_;
  ControllerMemory memory_;
  double holdWindow_;
  StopRecord& record_;
};

}  // namespace ridersim

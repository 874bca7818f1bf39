#pragma once
// DisturbanceMonitor: how the vehicle answers each push or gust (model/external_forces.h), at the
// controller's samples, from the ground truth, for summary.json's `disturbances`.
//
// Each force's response window runs from its start to the next force's start (or the end of the run).
// Everything is measured from the sample at the start, relative to what the set-point asks, so that
// the same numbers mean the same at standstill and at speed:
//  - pitch change: chassis pitch minus its value at the start;
//  - speed change: (speed - speed set-point) minus its value at the start;
//  - offset: the distance moved along the heading at the start minus the distance the position
//    reference moved (control/controller_memory.h), from the start. At standstill the reference stays
//    put and the offset is the displacement from where the vehicle was pushed. The travel is its
//    largest magnitude, the final offset its value at the window's end (the position feedback brings a
//    balanced vehicle back to its reference, so it should be small).
//  - settled: from the last sample where |speed change| >= settleSpeed or |pitch change| >= settlePitch,
//    the vehicle stayed within both for at least settleHold seconds before the window ended; the
//    settling time is that last sample's time minus the start.

#include <vector>

#include "control/controller_memory.h"
#include "core/simbody.h"
#include "model/disturbance_spec.h"
#include "model/external_forces.h"
#include "model/rig.h"

namespace ridersim {

struct DisturbanceResponse {
  double start = 0, end = 0;   ///< the force's pulse [s]
  double windowEnd = 0;        ///< the next force's start, or +infinity [s]
  bool observed = false;       ///< a sample at or after the start was seen
  double pitch0 = 0, speedError0 = 0, reference0 = 0;  ///< at the start [rad, m/s, m]
  SimTK::Vec3 position0{0}, heading0{1, 0, 0};         ///< axle midpoint on the ground, heading [m, 1]
  SimTK::Vec3 direction{0};    ///< the force's direction, once it acts (unit, Ground)
  double peakPitch = 0, peakPitchTime = 0;   ///< largest |pitch change| [rad], when [s]
  double peakSpeedChange = 0;                ///< largest |speed change| [m/s]
  double travel = 0, travelTime = 0;         ///< largest |offset| [m], when [s]
  double lastUnsettled = 0;                  ///< last sample outside the settling band [s]
  double lastTime = 0;                       ///< last sample in the window [s]
  double finalOffset = 0;                    ///< the offset at the last sample [m]
};

class DisturbanceMonitor : public SimTK::PeriodicEventHandler {
 public:
  DisturbanceMonitor(const Rig& rig, const ControllerMemory& memory, const ExternalForces& forces,
                     std::vector<ExternalForceSpec> specs, double period, std::vector<DisturbanceResponse>& out);
  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;
  /// Takes the sample `state` (realized to Velocity at least).
  void observe(const SimTK::State& state) const;

 private:
  void observeOne(const SimTK::State& state, int k) const;

  const Rig& rig_;
  ControllerMemory memory_;
  const ExternalForces& forces_;
  std::vector<ExternalForceSpec> specs_;
  std::vector<DisturbanceResponse>& out_;
};

/// Whether the response settled within its window (see the header comment), given its force's spec.
bool settled(const DisturbanceResponse& r, const ExternalForceSpec& spec);

}  // namespace ridersim

#pragma once
// SafetyDetector: Simbody TriggeredEventHandlers that watch for an emergency and put the controller
// into its safety state (ControllerMode::Braking), as in the paper's section VI.D.
//
// Two witnesses, each its own handler (Simbody localises each sign change in time):
// - platform force: w = threshold - (F(t) - F_static), where F is the downward force the driver exerts
//   on the platform and F_static its value standing still; it fires when the rise passes the threshold
//   (default 150 N, Fig. 18). Needs Stage::Acceleration.
// - pitch: w = limit - |pitch| from the IMU; fires when the chassis pitches past the limit.
// A witness fires once: after the trip it returns +1, a rising transition Simbody ignores.

#include <functional>
#include <memory>

#include "control/controller_memory.h"
#include "control/event_log.h"
#include "core/simbody.h"
#include "vehicle/vehicle_sensors.h"

namespace ridersim {

/// The downward force [N] the driver exerts on the platform, at a state realized to Acceleration.
using PlatformForceFunction = std::function<double(const SimTK::State&)>;

struct SafetySettings {
  double forceRiseThreshold = 150;  ///< [N]
  double staticPlatformForce = 0;   ///< F_static [N], measured standing still
  double pitchLimit = 0.26;         ///< [rad]
};

class PlatformForceWitness : public SimTK::TriggeredEventHandler {
 public:
  PlatformForceWitness(const ControllerMemory& memory, PlatformForceFunction force, SafetySettings settings,
                       std::shared_ptr<EventLog> log);
  SimTK::Real getValue(const SimTK::State& state) const override;
  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;

 private:
  ControllerMemory memory_;
  PlatformForceFunction force_;
  SafetySettings settings_;
  std::shared_ptr<EventLog> log_;
};

class PitchWitness : public SimTK::TriggeredEventHandler {
 public:
  PitchWitness(const ControllerMemory& memory, const VehicleSensors& sensors, SafetySettings settings,
               std::shared_ptr<EventLog> log);
  SimTK::Real getValue(const SimTK::State& state) const override;
  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;

 private:
  ControllerMemory memory_;
  const VehicleSensors& sensors_;
  SafetySettings settings_;
  std::shared_ptr<EventLog> log_;
};

}  // namespace ridersim

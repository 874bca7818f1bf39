#pragma once
// SafetyDetector: a Simbody PeriodicEventHandler that watches for an emergency at the balance
// controller's samples and puts the controller into its safety state (ControllerMode::Braking), as in
// the paper's section VI.D.
//
// Two detectors, read at every controller sample (a real vehicle's detector runs on the controller's
// samples too):
// - platform force: fires when the rise F(t) - F_static of the downward force the driver exerts on the
//   platform passes the threshold (default 150 N, Fig. 18); F needs Stage::Acceleration;
// - pitch: fires when |pitch| from the IMU passes the limit.
// The trip is acted on at the sample that sees it (braking starts there, before the controller's
// command of that sample); the logged trigger time is the crossing itself, interpolated linearly
// between the two samples that bracket it. It fires once.
//
// Why not a TriggeredEventHandler: a witness needs Stage::Acceleration at every step and makes Simbody
// localise the crossing by extra steps, while the controller acts only at its samples anyway. Register
// the detector before the controller so that a trip changes that sample's command.

#include <functional>
#include <memory>
#include <optional>

#include "control/controller_memory.h"
#include "core/simbody.h"
#include "control/event_log.h"
#include "vehicle/vehicle_sensors.h"

namespace ridersim {

/// The downward force [N] the driver exerts on the platform, at a state realized to Acceleration.
using PlatformForceFunction = std::function<double(const SimTK::State&)>;

struct SafetySettings {
  double forceRiseThreshold = 150;  ///< [N]
  double staticPlatformForce = 0;   ///< F_static [N], measured standing still
  double pitchLimit = 0.26;         ///< [rad]
};

/// How far a watched signal is past its limit: positive once tripped [the signal's unit].
struct SampledExcess {
  double time = 0;   ///< [s]
  double value = 0;  ///< signal - limit
};

/// Time [s] at which the excess crossed zero between two samples (linear interpolation), or the later
/// sample's time if the earlier one was already past the limit.
double crossingTime(const SampledExcess& before, const SampledExcess& after);

class SafetyDetector : public SimTK::PeriodicEventHandler {
 public:
  SafetyDetector(const SimTK::MultibodySystem& system, const ControllerMemory& memory, PlatformForceFunction force,
                 const VehicleSensors& sensors, SafetySettings settings, double period, std::shared_ptr<EventLog> log);
  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;

 private:
  const SimTK::MultibodySystem& system_;
  ControllerMemory memory_;
  PlatformForceFunction force_;
  const VehicleSensors& sensors_;
  SafetySettings settings_;
  std::shared_ptr<EventLog> log_;
  // The previous sample of each signal, for the crossing time. A run only moves forward in time and
  // every sample is handled once, so the handler may keep them.
  mutable std::optional<SampledExcess> lastForce_, lastPitch_;
};

}  // namespace ridersim

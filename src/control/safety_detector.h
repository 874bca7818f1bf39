#pragma once
// SafetyDetector: the panic detectors of the driver's platform force (panic_detectors.h: absolute
// rise, rise relative to the standing force, dF/dt with a debounce) and the pitch trigger, at the
// balance controller's samples; the ones the scenario selects brake the vehicle to a stop, as in the
// paper's section VI.D.
//
// Every panic detector is evaluated at every sample until the first safety action, acting or not: the
// run's summary gives each one's peak statistic and the time it would have fired. After an action the
// force reflects the braking, not the rider, so the record stops there.
// The trip is acted on from the controller's next sample; the logged trigger time is the crossing
// itself, interpolated linearly between the two samples that bracket it. It acts once.
//
// The obstacle gate (the product controller only: ControllerMemory::obstacleGateUntil). A kerb's
// impact shakes the platform force by more than a crouch (G-kerb-3cm at 2.2 m/s: +1300 N, the
// relative detector tripped at the impact's first sample and the braked vehicle fell on the kerb's
// top). While the controller sees a wheel's transient the panic detectors record as always but do not
// brake; a trip meanwhile is acted on at the first sample after the gate if its statistic is still
// past the threshold (a crouch held through the obstacle is still braked). The impact's first
// sample trips the detector before the controller has seen the wheel's transient (the wheel's slip
// grows over a few ms), so with the product controller a trip waits `obstacleConfirm` (10 ms) for a
// gate before it brakes; the trip's logged time is its crossing as always. The pitch trigger is not
// gated. With the paper's law no gate opens and a trip brakes at once.
//
// The base's acceleration (the product controller only: SafetySettings::baseAccelerationMass). A
// rider standing still on a base that accelerates upward at a_z presses on the platform with m·a_z
// more than standing: climbing a kerb from standstill (0.5 m/s, 100-130 kg riders) the base rises at
// 1.0-1.7 m/s² and the platform force by up to 170 N, past the absolute detector's 150 N, below the
// obstacle gate's 3 m/s² jolt. The detectors read the force less (F_static/g)·a_z, a_z from the
// accelerometer's vertical channel: what is left is the rider's own motion on the platform. The
// channel's noise enters the force times the rider's mass (an MPU-6050-class 0.09 m/s² per 1 kHz
// sample: 9 N for 100 kg, a seventeenth of the 150 N threshold).
//
// Why not a TriggeredEventHandler: a witness needs Stage::Acceleration at every step and makes Simbody
// localise the crossing by extra steps, while the controller acts only at its samples anyway.

#include <functional>
#include <memory>
#include <optional>

#include <vector>

#include "control/panic_detectors.h"
#include "control/safety_mode.h"
#include "core/simbody.h"
#include "vehicle/vehicle_sensors.h"

namespace ridersim::control {

/// The downward force [N] the driver exerts on the platform, at a state realized to Acceleration.
using PlatformForceFunction = std::function<double(const SimTK::State&)>;

struct SafetySettings {
  PanicDetectorSettings panic;                  ///< thresholds and F_static
  std::vector<PanicDetectorKind> acting{PanicDetectorKind::Absolute};  ///< those that brake; others only record
  std::optional<double> pitchLimit;             ///< |pitch| that brakes [rad]; empty: none (a run: the scenario's)
  /// A trip brakes only if no obstacle gate opens this long after it [s] (the product controller's
  /// obstacle_confirm_s; 0: at once, the paper's law).
  double obstacleConfirm = 0;
  /// The panic detectors read the platform force less this mass times the base's vertical acceleration
  /// (ControllerMemory::baseVerticalAcceleration) [kg]: the rider's standing weight over g with the
  /// product controller's `detector_base_compensation`, 0 (the raw force) otherwise.
  double baseAccelerationMass = 0;
};

/// How far a watched signal is past its limit: positive once tripped [the signal's unit].
struct SampledExcess {
  double time = 0;   ///< [s]
  double value = 0;  ///< signal - limit
};

/// Time [s] at which the excess crossed zero between two samples (linear interpolation), or the later
/// sample's time if the earlier one was already past the limit.
double crossingTime(const SampledExcess& before, const SampledExcess& after);

/// The event each panic detector logs when it acts.
RunEventKind triggerEventOf(PanicDetectorKind kind);

class SafetyDetector : public SafetyMode {
 public:
  /// `record` receives every detector's statistics (the summary reads it after the run).
  SafetyDetector(const SimTK::MultibodySystem& system, const ControllerMemory& memory, PlatformForceFunction force,
                 const vehicle::VehicleSensors& sensors, SafetySettings settings, double period, std::shared_ptr<EventLog> log,
                 std::shared_ptr<PanicDetectors> record);
  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;

 private:
  const SimTK::MultibodySystem& system_;
  PlatformForceFunction force_;
  const vehicle::VehicleSensors& sensors_;
  SafetySettings settings_;
  // The detectors keep their last samples, for the crossing time and the rate. A run only moves
  // forward in time and every sample is handled once, so the handler may keep them.
  std::shared_ptr<PanicDetectors> detectors_;
  mutable std::optional<SampledExcess> lastPitch_;
  mutable std::optional<PanicDetectorKind> pending_;  // the first acting detector that tripped
  mutable double pendingSince_ = 0;                   // the sample that saw it [s]
  mutable bool pendingGated_ = false;                 // an obstacle gate opened since
};

}  // namespace ridersim::control

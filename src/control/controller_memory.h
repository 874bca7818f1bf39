#pragma once
// The controller's memory between samples, kept in the Simbody State (discrete variables) so that it
// is part of the simulated system: reproducible, and consistent if Simbody re-handles a time.

#include <limits>

#include "control/controller_memory_values.h"
#include "core/simbody.h"

namespace ridersim::control {

class ControllerMemory {
 public:
  /// Allocates the variables in `forces` (before the topology is realized).
  explicit ControllerMemory(SimTK::GeneralForceSubsystem& forces, double initialSpeed = 0);

  ControllerMode mode(const SimTK::State& s) const;
  void setMode(SimTK::State& s, ControllerMode mode) const;
  /// A safety mode has taken over from the rider's set-point (what the recorder and the summary ask).
  bool safetyActive(const SimTK::State& s) const { return mode(s) != ControllerMode::Riding; }

  double speedReference(const SimTK::State& s) const { return speed_.getValue(s); }
  double positionReference(const SimTK::State& s) const { return position_.getValue(s); }
  double accelerationReference(const SimTK::State& s) const { return acceleration_.getValue(s); }
  void setReference(SimTK::State& s, double speed, double position, double acceleration) const;

  double yawRateReference(const SimTK::State& s) const { return yawRate_.getValue(s); }
  void setYawRateReference(SimTK::State& s, double r) const { yawRate_.setValue(s, r); }

  /// Braking start (time [s] and reference speed [m/s] when the safety state was entered).
  double brakingStartTime(const SimTK::State& s) const { return brakeTime_.getValue(s); }
  double brakingStartSpeed(const SimTK::State& s) const { return brakeSpeed_.getValue(s); }
  double brakingStartPosition(const SimTK::State& s) const { return brakePosition_.getValue(s); }
  /// Enters the Braking mode at the state's time from the current reference. `stopWithin` [s]: a
  /// controlled shutdown, which picks its deceleration to be at rest within that time and switches the
  /// motors off after a hold at rest (balance_controller.h); +infinity: an ordinary stop that holds.
  void startBraking(SimTK::State& s, double stopWithin = std::numeric_limits<double>::infinity()) const;
  /// The controlled shutdown's time to rest [s] (+infinity: an ordinary stop).
  double brakingDeadline(const SimTK::State& s) const { return brakeDeadline_.getValue(s); }
  /// When the vehicle came to rest (entered Stopped) [s].
  double stopTime(const SimTK::State& s) const { return stopTime_.getValue(s); }
  void setStopTime(SimTK::State& s, double t) const { stopTime_.setValue(s, t); }

  /// The chassis pitch the controller holds the vehicle at [rad], 0 but while a speed limiter tilts the
  /// platform back (control/speed_limiter.h); the driver's lean set-point reads the pitch from it.
  double pitchReference(const SimTK::State& s) const { return pitchRef_.getValue(s); }
  void setPitchReference(SimTK::State& s, double pitch) const { pitchRef_.setValue(s, pitch); }

  /// The largest |speed reference| a safety mode allows while riding [m/s] (no cap: +infinity).
  double speedCap(const SimTK::State& s) const { return speedCap_.getValue(s); }
  void setSpeedCap(SimTK::State& s, double cap) const { speedCap_.setValue(s, cap); }

  /// The last command: total and differential wheel torque [N·m].
  double totalTorque(const SimTK::State& s) const { return torque_.getValue(s); }
  double differentialTorque(const SimTK::State& s) const { return diffTorque_.getValue(s); }
  void setTorques(SimTK::State& s, double total, double differential) const;
  /// The rider detection found nobody on the platform: the controller balances the vehicle alone
  /// (with its riderless gains, if it has them: balance_controller.h).
  bool riderless(const SimTK::State& s) const { return riderless_.getValue(s) != 0; }
  void setRiderless(SimTK::State& s) const { riderless_.setValue(s, 1); }
  /// Since when both load cells have read no foot [s]; < 0: a foot is on (set by the rider detection).
  double feetOffSince(const SimTK::State& s) const { return feetOffSince_.getValue(s); }
  void setFeetOffSince(SimTK::State& s, double t) const { feetOffSince_.setValue(s, t); }

  /// Until when the product controller has seen a wheel hit or leave the ground [s]: the safety
  /// detector's obstacle gate (product_law.h); -infinity with the paper's law.
  double obstacleGateUntil(const SimTK::State& s) const { return obstacleGateUntil_.getValue(s); }
  /// The base's vertical acceleration the product controller read at its last sample [m/s²]; 0 with
  /// the paper's law.
  double baseVerticalAcceleration(const SimTK::State& s) const { return baseVerticalAcceleration_.getValue(s); }

  /// All of the above at once: what the balance law takes and gives back at a sample.
  ControllerMemoryValues values(const SimTK::State& s) const;
  /// Writes back what a controller sample may change: the mode, the references, the stop time and the
  /// torques (the braking start, the cap, the pitch reference and the rider flag belong to the safety
  /// modes and the rider detection, which set them through the accessors above).
  void setSampleValues(SimTK::State& s, const ControllerMemoryValues& v) const;

 private:
  // The product controller's (ProductMemoryValues, in its order).
  SimTK::Measure_<double>::Variable productStarted_, speedEstimate_, positionEstimate_, accelerometerVelocity_,
      accelerometerVerticalVelocity_, baseVerticalAcceleration_,
      wheelSpeed_[2], riderlessSince_, obstacleGateUntil_, headingError_, spinAcceleration_[2], stopPlanned_,
      planPitch_, planHold_, planDuration_, planSpeed_;
  SimTK::Measure_<double>::Variable mode_, speed_, position_, acceleration_, yawRate_, brakeTime_,
      brakeSpeed_, brakePosition_, brakeDeadline_, stopTime_, torque_, diffTorque_, speedCap_, pitchRef_, riderless_,
      feetOffSince_;
};

}  // namespace ridersim::control

#pragma once
// The torque a motor's drive lets through (paper, Table I; bodies/vehicle.yaml `motor`).
//
// The motor is an ideal torque generator behind a current-controlled drive, so the applied torque is
// the commanded one, limited in two ways that are always reported:
// - torque: |tau| <= peak torque;
// - speed: in the driving direction (tau and shaft speed omega of the same sign) the limit falls
//   linearly from the peak torque at (rated speed - taper) to zero at the rated speed and beyond,
//   so the drive never pushes the motor past its rated speed; braking torque is always allowed.

#include "vehicle/vehicle_spec.h"

namespace ridersim::vehicle {

struct MotorOutput {
  double commanded = 0;        ///< [N·m] at the motor shaft
  double applied = 0;          ///< [N·m] at the motor shaft, after the limits
  bool torqueLimited = false;  ///< |commanded| exceeded the peak torque
  bool speedLimited = false;   ///< the speed limit cut the driving torque
  bool saturated() const { return torqueLimited || speedLimited; }
};

/// The limits above for a commanded torque [N·m] at a shaft speed [rad/s] (rotor relative to stator).
MotorOutput limitMotorTorque(const MotorSpec& motor, double commanded, double shaftSpeed);

}  // namespace ridersim::vehicle

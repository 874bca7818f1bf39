#include "control/traction_control.h"

#include <algorithm>
#include <cmath>

namespace ridersim::control {

double slipRatio(double slip, double speed, double floorSpeed) {
  return slip / std::max(std::abs(speed), floorSpeed);
}

double tractionShare(const TractionLimits& l, double slip, double speed, double relativeAcceleration,
                     double torqueSign) {
  // Only slip and spin-up in the direction the torque drives the wheel: the torque causes them. A wheel
  // slipping against its torque is braked by it (the slip damping's job), which does not need cutting.
  // Compared as slip velocities, the ratios times the speed they are taken against: the same share as
  // slipRatio(slip, speed, floor) against the ratios, and up to the floor the same arithmetic as the
  // slip-velocity thresholds it replaced (the shipped ratios times the floor are 0.15 and 0.35 exactly).
  const double against = std::max(std::abs(speed), l.floorSpeed);
  const double onset = l.slipRatioOnset * against, limit = l.slipRatioLimit * against;
  const double drivenSlip = torqueSign * slip, drivenAcceleration = torqueSign * relativeAcceleration;
  const double bySlip = std::clamp((limit - drivenSlip) / (limit - onset), 0.0, 1.0);
  const double half = 0.5 * l.spinAcceleration;
  const double bySpin = std::clamp((l.spinAcceleration - drivenAcceleration) / half, 0.0, 1.0);
  return std::min(bySlip, bySpin);
}

double spinAccelerationLimit(double spinAcceleration, double freeWheelShare, double lastTorque, double spinInertia,
                             double radius) {
  return std::max(spinAcceleration, freeWheelShare * radius * std::abs(lastTorque) / spinInertia);
}

double filteredSpinAcceleration(double previous, double relativeAcceleration, double timeConstant, double dt) {
  if (timeConstant <= 0) return relativeAcceleration;
  return relativeAcceleration + (previous - relativeAcceleration) * std::exp(-dt / timeConstant);
}

}  // namespace ridersim::control

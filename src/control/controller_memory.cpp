#include "control/controller_memory.h"

#include <limits>

namespace ridersim {

namespace {
// Controller memory changes only in event handlers; Stage::Dynamics is the earliest stage a change
// must invalidate (the motor torques read it).
SimTK::Measure_<double>::Variable variable(SimTK::GeneralForceSubsystem& forces, double initial) {
  return SimTK::Measure_<double>::Variable(forces, SimTK::Stage::Dynamics, initial);
}
}  // namespace

ControllerMemory::ControllerMemory(SimTK::GeneralForceSubsystem& forces, double initialSpeed)
    : mode_(variable(forces, 0)), speed_(variable(forces, initialSpeed)), position_(variable(forces, 0)),
      acceleration_(variable(forces, 0)), yawRate_(variable(forces, 0)), brakeTime_(variable(forces, 0)),
      brakeSpeed_(variable(forces, 0)), brakePosition_(variable(forces, 0)),
      brakeDeadline_(variable(forces, std::numeric_limits<double>::infinity())), stopTime_(variable(forces, 0)),
      torque_(variable(forces, 0)), diffTorque_(variable(forces, 0)),
      speedCap_(variable(forces, std::numeric_limits<double>::infinity())), pitchRef_(variable(forces, 0)),
      riderless_(variable(forces, 0)) {}

ControllerMode ControllerMemory::mode(const SimTK::State& s) const {
  return static_cast<ControllerMode>(static_cast<int>(mode_.getValue(s)));
}

void ControllerMemory::setMode(SimTK::State& s, ControllerMode mode) const {
  mode_.setValue(s, static_cast<double>(static_cast<int>(mode)));
}

void ControllerMemory::setReference(SimTK::State& s, double speed, double position, double acceleration) const {
  speed_.setValue(s, speed);
  position_.setValue(s, position);
  acceleration_.setValue(s, acceleration);
}

void ControllerMemory::startBraking(SimTK::State& s, double stopWithin) const {
  setMode(s, ControllerMode::Braking);
  brakeDeadline_.setValue(s, stopWithin);
  brakeTime_.setValue(s, s.getTime());
  brakeSpeed_.setValue(s, speedReference(s));
  brakePosition_.setValue(s, positionReference(s));
}

void ControllerMemory::setTorques(SimTK::State& s, double total, double differential) const {
  torque_.setValue(s, total);
  diffTorque_.setValue(s, differential);
}

}  // namespace ridersim

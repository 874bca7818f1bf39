#include "control/controller_memory.h"

#include <limits>

namespace ridersim::control {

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
      riderless_(variable(forces, 0)), feetOffSince_(variable(forces, -1)) {
  productStarted_ = variable(forces, 0);
  speedEstimate_ = variable(forces, 0);
  positionEstimate_ = variable(forces, 0);
  accelerometerVelocity_ = variable(forces, 0);
  accelerometerVerticalVelocity_ = variable(forces, 0);
  baseVerticalAcceleration_ = variable(forces, 0);
  for (auto& w : wheelSpeed_) w = variable(forces, 0);
  riderlessSince_ = variable(forces, -1);
  obstacleGateUntil_ = variable(forces, -std::numeric_limits<double>::infinity());
  headingError_ = variable(forces, 0);
  for (auto& a : spinAcceleration_) a = variable(forces, 0);
  for (auto* plan : {&stopPlanned_, &planPitch_, &planHold_, &planDuration_, &planSpeed_}) *plan = variable(forces, 0);
}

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

ControllerMemoryValues ControllerMemory::values(const SimTK::State& s) const {
  ControllerMemoryValues v;
  v.mode = mode(s);
  v.speedReference = speedReference(s);
  v.positionReference = positionReference(s);
  v.accelerationReference = accelerationReference(s);
  v.yawRateReference = yawRateReference(s);
  v.brakingStartTime = brakingStartTime(s);
  v.brakingStartSpeed = brakingStartSpeed(s);
  v.brakingStartPosition = brakingStartPosition(s);
  v.brakingDeadline = brakingDeadline(s);
  v.stopTime = stopTime(s);
  v.totalTorque = totalTorque(s);
  v.differentialTorque = differentialTorque(s);
  v.speedCap = speedCap(s);
  v.pitchReference = pitchReference(s);
  v.riderless = riderless(s);
  v.feetOffSince = feetOffSince(s);
  ProductMemoryValues& p = v.product;
  p.started = productStarted_.getValue(s) != 0;
  p.speedEstimate = speedEstimate_.getValue(s);
  p.positionEstimate = positionEstimate_.getValue(s);
  p.accelerometerVelocity = accelerometerVelocity_.getValue(s);
  p.accelerometerVerticalVelocity = accelerometerVerticalVelocity_.getValue(s);
  p.baseVerticalAcceleration = baseVerticalAcceleration_.getValue(s);
  for (int i = 0; i < 2; ++i) p.wheelSpeed[i] = wheelSpeed_[i].getValue(s);
  p.riderlessSince = riderlessSince_.getValue(s);
  p.obstacleGateUntil = obstacleGateUntil_.getValue(s);
  p.headingError = headingError_.getValue(s);
  for (int i = 0; i < 2; ++i) p.spinAcceleration[i] = spinAcceleration_[i].getValue(s);
  p.stopPlanned = stopPlanned_.getValue(s) != 0;
  p.stopPlan = {planPitch_.getValue(s), planHold_.getValue(s), planDuration_.getValue(s), planSpeed_.getValue(s)};
  return v;
}

void ControllerMemory::setSampleValues(SimTK::State& s, const ControllerMemoryValues& v) const {
  setMode(s, v.mode);
  setReference(s, v.speedReference, v.positionReference, v.accelerationReference);
  setYawRateReference(s, v.yawRateReference);
  setStopTime(s, v.stopTime);
  setTorques(s, v.totalTorque, v.differentialTorque);
  const ProductMemoryValues& p = v.product;
  if (!p.started) return;  // the paper's law: its variables stay as they were allocated
  productStarted_.setValue(s, 1);
  speedEstimate_.setValue(s, p.speedEstimate);
  positionEstimate_.setValue(s, p.positionEstimate);
  accelerometerVelocity_.setValue(s, p.accelerometerVelocity);
  accelerometerVerticalVelocity_.setValue(s, p.accelerometerVerticalVelocity);
  baseVerticalAcceleration_.setValue(s, p.baseVerticalAcceleration);
  for (int i = 0; i < 2; ++i) wheelSpeed_[i].setValue(s, p.wheelSpeed[i]);
  riderlessSince_.setValue(s, p.riderlessSince);
  obstacleGateUntil_.setValue(s, p.obstacleGateUntil);
  headingError_.setValue(s, p.headingError);
  for (int i = 0; i < 2; ++i) spinAcceleration_[i].setValue(s, p.spinAcceleration[i]);
  stopPlanned_.setValue(s, p.stopPlanned ? 1 : 0);
  planPitch_.setValue(s, p.stopPlan.pitch);
  planHold_.setValue(s, p.stopPlan.hold);
  planDuration_.setValue(s, p.stopPlan.duration);
  planSpeed_.setValue(s, p.stopPlan.speed);
}

}  // namespace ridersim::control

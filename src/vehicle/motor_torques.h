#pragma once
// The two drive motors as one Simbody force element: each applies its limited torque (motor_limits.h)
// between its rotor and the chassis (the stator), so the gear constraint carries it to the wheel and
// the reaction to the chassis.
//
// Input: the commanded shaft torque of each motor, a discrete state variable (Measure::Variable) that a
// controller sets, typically in a PeriodicEventHandler (zero-order hold). Output: the applied torque
// and the saturation flags, from any state.
//
// Sign: a positive torque drives the rotor, and through the gear the wheel, in the forward-rolling
// sense; the chassis receives the reaction (pitching it back), as the planar model's B_f = [-1, +1].
// When the rotors have no inertia they are not bodies: the motor then acts on the wheel's joint with
// the gear ratio applied (torque N·tau, shaft speed N·u_wheel), which is the same mechanics.

#include "core/simbody.h"
#include "vehicle/motor_limits.h"
#include "core/side.h"

namespace ridersim::vehicle {

/// Where a motor's torque enters the multibody model.
struct MotorShaft {
  SimTK::MobilizedBody joint;  ///< the rotor's pin (or the wheel's, without a rotor body)
  double ratio = 1;            ///< shaft angle per joint angle: 1 for a rotor, N for the wheel
};

class MotorTorques : public SimTK::Force::Custom {
 public:
  MotorTorques() = default;
  MotorTorques(SimTK::GeneralForceSubsystem& forces, const MotorSpec& motor, const MotorShaft& left,
               const MotorShaft& right);

  /// Sets the commanded shaft torque [N·m] of one motor (invalidates Stage::Dynamics).
  void setCommand(SimTK::State& state, Side side, double torque) const;
  double command(const SimTK::State& state, Side side) const;
  /// Applied torque and saturation flags; `state` realized to Stage::Velocity.
  MotorOutput output(const SimTK::State& state, Side side) const;
  /// Shaft speed [rad/s], rotor relative to the chassis.
  double shaftSpeed(const SimTK::State& state, Side side) const;

  class Implementation;

 private:
  const Implementation& impl() const;
};

}  // namespace ridersim::vehicle

#pragma once
// The gearbox and belt between a motor rotor and its wheel as the paper writes them (eq. 8,
// a·omega_1 + b·omega_2 = 0): the nonholonomic constraint u_rotor - N·u_wheel = 0 on the two pins'
// speeds, N = tau_g·tau_b. Its multiplier is the torque the gear transmits, applied +lambda to the
// rotor and -N·lambda to the wheel (and the reactions to the chassis through the pins).
//
// Same mechanics as Constraint::SpeedCoupler with a linear Function, without the general
// function's evaluation and derivative overhead on every call (the gear is in the inner loop of
// every realization).

#include "core/simbody.h"

namespace ridersim::vehicle {

class GearCoupling : public SimTK::Constraint::Custom {
 public:
  GearCoupling() = default;
  /// Couples the single speeds of `rotor` and `wheel` (both one-dof mobilizers) with ratio `ratio`.
  GearCoupling(SimTK::SimbodyMatterSubsystem& matter, const SimTK::MobilizedBody& rotor,
               const SimTK::MobilizedBody& wheel, double ratio);
};

}  // namespace ridersim::vehicle

#pragma once
// The product controller's traction control: the share of the balance torque a wheel is given, from
// how it slips against the ground-speed estimate and how fast it accelerates relative to the vehicle,
// both counted in the direction the torque drives it. A gripping wheel gets all of it; one that slips
// past the limit, or spins up at its torque over its own inertia (unloaded: a kerb's top, a step's
// edge, in the air, ice), gets none, and only the slip damping acts on it: it is held at the estimated
// ground speed, so that it lands or regrips without a slip spike.

namespace ridersim::control {

struct TractionLimits {
  double slipOnset = 0;         ///< slip where the share starts to fall [m/s]
  double slipLimit = 0;         ///< slip where it is zero [m/s]
  double spinAcceleration = 0;  ///< relative acceleration where it is zero (falling from half of it) [m/s²]
};

/// The share in [0, 1] for a wheel with `slip` = R·omega - v_hat [m/s] and relative acceleration
/// [m/s²], driven in the direction `torqueSign` (±1) by the balance torque.
double tractionShare(const TractionLimits& limits, double slip, double relativeAcceleration, double torqueSign);

}  // namespace ridersim::control

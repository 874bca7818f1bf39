#pragma once
// The product controller's traction control: the share of the balance torque a wheel is given, from
// how it slips against the ground-speed estimate and how fast it accelerates relative to the vehicle,
// both counted in the direction the torque drives it. A gripping wheel gets all of it; one that slips
// past the limit, or spins up at its torque over its own inertia (unloaded: a kerb's top, a step's
// edge, in the air, ice), gets none, and only the slip damping acts on it: it is held at the estimated
// ground speed, so that it lands or regrips without a slip spike.
//
// The spin gate can read the wheel's relative acceleration low-passed over a few samples
// (filteredSpinAcceleration) instead of one sample's. Why: a loaded tyre passes a torque step by slipping a little
// more: its slip velocity settles within about J_w/(R²·c) (c the tyre's slip damping; 0.55 ms at the
// static load, under one 1 ms sample), so one sample's acceleration reads a step of dT as dT/(R·c·T_s),
// about 0.7 m/s² per N·m at the static load, and a 9 N·m step already looks like a 6 m/s² spin-up. The
// gate then cut the torque it had just given, the next sample read the wheel slowing and gave it back:
// on a kerb with the other wheel in the air the loaded wheel's drive alternated 77 / -10 N·m sample by
// sample (src/control/README.md, "The yaw loop"). A wheel that really spins up (in the air: R·T/J_w,
// about 80 m/s² at 50 N·m) keeps accelerating and passes the gate through the filter within a sample or
// two. The filter is `controller.product.spin_filter_s`, 0 (one sample's reading) by default: on the
// vehicle it made the 45° kerb worse (src/control/README.md, "The yaw loop").

namespace ridersim::control {

// The slip is read as a slip ratio, kappa = (R·omega - v_hat)/max(|v_hat|, v_floor), as ABS and traction
// control read it: a real tyre's force follows kappa, so the slip velocity it needs for a given force
// grows with speed (the brush: v_s = F·|V|/C_kappa), and a threshold in m/s set for one speed cuts a
// gripping tyre at a higher one. Near standstill kappa is undefined; below v_floor the thresholds are
// slip velocities, kappa·v_floor.

struct TractionLimits {
  double slipRatioOnset = 0;    ///< slip ratio where the share starts to fall [1]
  double slipRatioLimit = 0;    ///< slip ratio where it is zero [1]
  double floorSpeed = 0;        ///< below this speed the slip ratio is taken against it [m/s]
  double spinAcceleration = 0;  ///< relative acceleration where it is zero (falling from half of it) [m/s²]
};

/// The slip ratio kappa = slip / max(|speed|, floorSpeed) [1] of a wheel slipping at `slip` =
/// R·omega - v [m/s] on a vehicle at `speed` v [m/s].
double slipRatio(double slip, double speed, double floorSpeed);

/// The share in [0, 1] for a wheel with `slip` = R·omega - v_hat [m/s] on a vehicle at `speed` = v_hat
/// [m/s] and relative acceleration [m/s²] (the spin gate's reading: filteredSpinAcceleration), driven in
/// the direction `torqueSign` (±1) by the balance torque.
double tractionShare(const TractionLimits& limits, double slip, double speed, double relativeAcceleration,
                     double torqueSign);

/// The relative acceleration [m/s²] where the spin gate has cut a wheel's share: `spinAcceleration`, or
/// `freeWheelShare` of the acceleration R·|lastTorque|/J a wheel of spin inertia `spinInertia` [kg·m²]
/// and rolling radius `radius` [m] would take in the air under the last sample's torque [N·m], if that
/// is larger. Why: a wheel in the air accelerates at its torque over its own inertia, a loaded one far
/// less; a wheel rolling over an edge turns about it, its rim faster than the vehicle moves forward,
/// while the impact slows the vehicle more than the wheel, and a fixed limit reads that loaded wheel
/// as spinning up.
double spinAccelerationLimit(double spinAcceleration, double freeWheelShare, double lastTorque, double spinInertia,
                             double radius);

/// The spin gate's reading after one sample of `dt` [s]: the wheel's relative acceleration
/// `relativeAcceleration` [m/s²] through a first-order low-pass of time constant `timeConstant` [s],
/// from `previous`, discretized exactly for an input held over the sample (0: the sample's own value).
double filteredSpinAcceleration(double previous, double relativeAcceleration, double timeConstant, double dt);

}  // namespace ridersim::control

#pragma once
// How the product controller shares the balance torque C and the yaw loop's differential torque dC
// between the two motors: balance first.
//
// Within the motors (allocateWheelTorques): each wheel can take at most tau_max (the motor's peak
// torque through the gear); (C ± dC)/2 past it would be cut by the motor on its own, and with a stiff
// yaw loop (control/yaw_loop.h) a large dC then takes the balance torque away with it: both wheels
// saturated in opposite directions sum to nothing. So C is kept (within 2·tau_max) and dC is limited
// to what is left, |dC| <= 2·tau_max - |C|: the vehicle never trades its balance for its heading.
//
// Over the wheels that grip (allocateOverGrip): traction control (control/traction_control.h) gives
// each wheel a share s of its torque, 0 for a wheel in the air or spinning. Cutting each wheel's
// (C ± dC)/2 by its own share takes the cut wheel's half of the balance torque away from the vehicle:
// on a 45° kerb with one wheel in the air the loaded wheel kept only (C + dC)/2, about nothing while
// the yaw loop's heading term asked dC ≈ -C, and the vehicle fell forward (src/control/README.md,
// "The yaw loop"). With one wheel on the ground that wheel's torque is both the balance and the turn,
// and balance comes first: the wheel that grips better takes, besides its own share, what the other
// loses as far as it grips better, (s_better - s_worse) times the other's torque. Both gripping, both
// keep (C ± dC)/2; both cut alike, both keep s·(C ± dC)/2 as before (traction control's cut stands);
// one in the air, the other carries s·C and the differential is given up. Selected by
// `controller.product.balance_over_grip`, off by default: on the 45° kerb the loaded wheel's whole
// balance torque turned the vehicle faster and it rolled over again (src/control/README.md, "The yaw loop").
//
// Within the roll-over limit (capTurningTorques): a wheel alone on the ground turns the vehicle with
// its torque T, the moment (T/R)·(b/2) on I_eff, I_eff·r' = (b/2R)·T, the yaw loop's own axis with T
// for dC (control/yaw_loop.h); the turn's lateral acceleration v·r tips the vehicle over its outer wheel
// past g·(b/2)/h. Each wheel's torque is held to what drives the yaw rate toward r_max = a_max/v no
// faster than the yaw loop's bandwidth: T <= K_r·(r_max - r) in the direction it turns the vehicle
// (right wheel forward, left wheel backward: r up), so that with the cap binding r' = w_r·(r_max - r)
// and r stays below r_max. It only withholds: a wheel is never reversed to turn the vehicle back (the
// yaw loop's job), and what it withholds is that wheel's share of the balance torque. With both wheels
// on the ground the yaw loop holds r near its reference, far from r_max, and the cap does not bind
// unless a turn already nears the limit. Selected by `controller.product.yaw.rollover_share`, 0 (off)
// by default: on the 45° kerb the static limit bound where the vehicle did not tip and the withheld
// balance torque made it fall in pitch (src/control/README.md, "The yaw loop").

#include <array>

namespace ridersim::control {

/// The wheels' shares of the torques, by sideIndex() [N·m]: left (C - dC)/2, right (C + dC)/2, with C
/// within ±2·maxWheelTorque and dC within what that leaves.
std::array<double, 2> allocateWheelTorques(double balanceTorque, double differentialTorque, double maxWheelTorque);

/// The wheels' torques after traction control, by sideIndex() [N·m]: `wheel` the split of
/// allocateWheelTorques, `share` each wheel's traction share in [0, 1] for the direction of its torque.
/// The worse-gripping wheel keeps s_w·T_w; the better one s_b·T_b + (s_b - s_w)·T_w, within ±maxWheelTorque.
std::array<double, 2> allocateOverGrip(const std::array<double, 2>& wheel, const std::array<double, 2>& share,
                                       double maxWheelTorque);

/// The wheels' torques `wheel` (by sideIndex() [N·m]) each within the roll-over cap: the yaw rate it
/// would drive alone on the ground, from the measured `yawRate` [rad/s], approaching ±`maxYawRate`
/// [rad/s] at most at the loop's bandwidth (`rateGain` K_r [N·m·s/rad], yawRateGain); never reversed.
/// Unchanged without a yaw axis (K_r 0) or without a limit (r_max infinite).
std::array<double, 2> capTurningTorques(const std::array<double, 2>& wheel, double rateGain, double yawRate,
                                        double maxYawRate);

}  // namespace ridersim::control

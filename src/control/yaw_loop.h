#pragma once
// The product controller's yaw loop (control/product_law.h): the differential wheel torque
//     dC = K_r·(r_ref - r) + K_psi·e_psi,   e_psi = ∫(r_ref - r) dt, |e_psi| <= e_max,
// a yaw-rate loop with heading hold. Designed on the vehicle's yaw axis: a differential torque dC
// (right wheel minus left) pushes the two tyres apart with ±dC/(2R) and turns the vehicle with the
// moment dC·b/(2R) (b the track width, R the rolling radius) against I_eff: the yaw inertia I_z of
// everything, rider included, about the vertical through the mass centre (measured at the run's start,
// sim/prepare_run.cpp) plus the wheels' spin inertia J_w that a yaw rate turns at ±r·b/(2R),
// 2·J_w·(b/2R)². With
//     K_r = w_r·I_eff·2R/b,   K_psi = K_r·w_psi
// the loop (I_eff/(b/2R))·r' = dC is a first-order yaw-rate loop of bandwidth w_r with an integral
// (the heading) whose zero is at w_psi.
//
// Why so stiff (src/control/README.md, "The yaw loop"): with one wheel unloaded (a 45° kerb's
// first impact lifts the other wheel; rolling over the loaded one keeps it up) traction control
// leaves the loaded wheel alone with its half of the balance torque, (C ∓ dC)/2, so the balance
// torque C itself turns the vehicle with C·b/(4R) and the yaw-rate loop alone holds it at r = C/K_r:
// 1.7 rad/s for C = 200 N·m with the paper's 120 N·m·s/rad, whose lateral acceleration v·r at
// 2 m/s rolls the vehicle over its loaded wheel. The heading term makes that r vanish while a
// wheel is lifted and brings the vehicle back onto the heading the rider was holding.

#include <cmath>

#include "core/fields.h"
#include "core/units.h"

namespace ridersim::control {

/// `controller.product.yaw`: the yaw loop's design (yaw_loop.h).
struct YawLoopSettings {
  double bandwidth = 300;        ///< w_r: the yaw-rate loop's bandwidth [1/s]
  double headingBandwidth = 4;   ///< w_psi: the heading integral's zero [1/s]; 0: no heading hold
  double headingErrorLimit = 0.35;  ///< e_max: the heading error the integral holds at most [rad]
  /// The roll-over cap (rolloverYawRate, control/torque_allocation.h capTurningTorques): the lateral
  /// acceleration a wheel's torque may drive, as a share of the one that tips the vehicle over its
  /// outer wheel, g·(b/2)/h [1]; 0: no cap.
  double rolloverShare = 0;

  template <class V>
  void fields(V& v) {
    using fields::Info;
    using yaml::Range;
    v.number(Info{"bandwidth_per_s", "the yaw-rate loop's bandwidth: K_r = w_r·I_z·2R/b with the yaw inertia I_z "
                  "measured at the start"}.in("1/s").within(Range::closed(1, 2000)), bandwidth);
    v.number(Info{"heading_bandwidth_per_s", "heading hold: the yaw-rate error's integral (the heading error) "
                  "fed back at K_r times this (0: no heading hold)"}.in("1/s").within(Range::closed(0, 100)),
             headingBandwidth);
    v.number(Info{"heading_error_limit_deg", "the heading error the heading hold integrates at most"}
                 .in("deg", units::kDegree).within(Range::closed(0, 180)), headingErrorLimit);
    v.number(Info{"rollover_share", "each wheel's torque is capped by the yaw rate it would drive alone on the ground: "
                  "the turn's lateral acceleration v·r held below this share of the g·(b/2)/h that tips the vehicle "
                  "over its outer wheel (h its mass centre above the ground, measured at the start; 0: no cap)"}
                 .within(Range::closed(0, 2)), rolloverShare);
  }
};

/// The vehicle's yaw axis as the loop sees it.
struct YawAxis {
  double inertia = 0;      ///< I_eff: yaw inertia with the wheels' differential spin [kg·m²]
  double trackWidth = 0;   ///< b [m]
  double rollingRadius = 0;  ///< R [m]
};

/// K_r [N·m·s/rad]: the yaw-rate gain of bandwidth `bandwidth` on `axis`; 0 when the axis is not known
/// (no inertia or track width: a settings struct built without a vehicle).
double yawRateGain(const YawAxis& axis, double bandwidth);

/// I_eff: the vehicle's yaw inertia about its mass centre, `yawInertia` [kg·m²], plus the two wheels'
/// spin inertia `wheelSpinInertia` (each, rotor through the gear included) that a yaw rate r turns at
/// ±r·b/(2R): seen at the yaw axis, 2·J_w·(b/2R)².
double effectiveYawInertia(double yawInertia, double wheelSpinInertia, double trackWidth, double rollingRadius);

/// The lateral acceleration that tips the vehicle over its outer wheel [m/s²]: its weight's moment about
/// that wheel's contact, M·g·(b/2), against the turn's inertial force at the mass centre, M·a·h; `h` the
/// mass centre's height above the ground [m], `gravity` [m/s²]; 0 without a track or a height.
double tippingAcceleration(double trackWidth, double comHeight, double gravity);

/// The yaw rate whose turn at `speed` [m/s] has the lateral acceleration v·r = `lateralAcceleration`
/// [m/s²] [rad/s]: the roll-over limit r_max = a/|v|; infinite at rest.
double rolloverYawRate(double lateralAcceleration, double speed);

/// One sample of the loop: the differential torque dC [N·m] for yaw-rate reference `yawRateRef` and
/// measured `yawRate` [rad/s], advancing the heading error `headingError` [rad] by the period `dt`.
double yawLoopTorque(const YawLoopSettings& s, double rateGain, double yawRateRef, double yawRate, double dt,
                     double& headingError);

}  // namespace ridersim::control

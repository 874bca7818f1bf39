#pragma once
// The planar model of control/planar_model.h with the wheels free to slip and the tyres partly
// unloaded: the model on which the product controller's load awareness is shown
// (control/product_law.h).
//
// The paper's model rolls without slip (x = R·phi). Here the axle position x, the pitch theta and the
// absolute wheel angle phi are separate coordinates, q = [x, theta, phi], and the tyres' longitudinal
// force is linear in the slip speed, F = c·(R·phi' - x'), with c the tyres' slip damping at zero slip
// (vehicle/tire_law.h: 1.5·mu_s·F_z / v_mus, summed over both wheels). A load fraction
// lambda = F_z / F_z,static in [0, 1] scales both what the ground gives: the slip damping (c = lambda·c0)
// and the support that makes the body an inverted pendulum (effective gravity lambda·g: an unloaded axle
// is one that accelerates downward, as on a kerb's top or a step's edge; lambda = 0 is a vehicle in
// free flight). Linearized about theta = 0:
//   [[M+2m, M l, 0], [M l, M l² + J, 0], [0, 0, 2 J_r]] q'' + diag(0, -M lambda g l, 0) q
//       = [F, -C, C - F R],  F = lambda c0 (R phi' - x').
// With lambda = 1 and c0 -> infinity it is the paper's model.

#include <vector>

#include <Eigen/Dense>

#include "control/planar_model.h"
#include "control/pole_placement.h"

namespace ridersim::control {

/// What the ground gives the loaded planar model.
struct WheelLoad {
  double fraction = 1;      ///< lambda = F_z / F_z,static [1]
  double slipDamping = 0;   ///< c0: both tyres' dF_x/dv_slip at the static load [N·s/m]
};

/// The product law's linear part (product_law.h), C = -G·[theta, x_hat/R, theta', v_hat/R]
/// - k_s·(phi' - v_hat/R), with the ground-speed estimate v_hat' = a + w_c·(R·phi' - v_hat) fusing an
/// ideal accelerometer (a = x'') with the wheel speed, and x_hat' = v_hat.
struct ProductLinearLaw {
  Eigen::RowVector4d gains;   ///< G, the balance gains (the paper's design)
  double slipGain = 0;        ///< k_s: torque per wheel-speed error from the estimate [N·m·s/rad]
  double crossover = 0;       ///< w_c: the estimate's crossover to the wheel speed [rad/s]; 0: x_hat = x, v_hat = x'
  /// tau: the position reference x_r leaks toward x_hat, x_r' = v_ref - (x_r - x_hat)/tau [s]; 0: none
  /// (x_r = v_ref = 0).
  double positionLeak = 0;
};

/// Closed-loop state matrices. State [x, theta, phi, x', theta', phi'] (paper) and, for the product
/// law with a crossover, [.., v_hat, x_hat]; with a position leak, the reference position x_r last.
Eigen::MatrixXd paperLoopOnLoad(const PlanarParameters& p, const WheelLoad& load, const Eigen::RowVector4d& gains);
Eigen::MatrixXd productLoopOnLoad(const PlanarParameters& p, const WheelLoad& load, const ProductLinearLaw& law);

/// The loop's stability margin: the largest real part of its eigenvalues [1/s], leaving out the zero
/// eigenvalues a lambda = 0 loop has for its conserved momenta (|eig| < 1e-7). Negative: stable.
double largestRealPart(const Eigen::MatrixXd& closedLoop);
/// The least damping ratio -Re/|eig| among the same eigenvalues (negative: unstable).
double leastDampingRatio(const Eigen::MatrixXd& closedLoop);

}  // namespace ridersim::control

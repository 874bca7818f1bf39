#pragma once
// The paper's tire model (section III, eqs. 1-7, Table II) as plain functions of the contact's
// kinematics: no Simbody here, so each law can be checked on its own.
//
// How the paper's equations are read:
// - Vertical (eqs. 3-5): F_z = k_z·d^theta + c_z·d' for a deflection d > 0 (d' its rate, positive when
//   the tire is being compressed); never negative: a tire does not pull the wheel down.
// - Longitudinal (eq. 1, Fig. 4): F_x = -mu(v_sx)·F_z opposes the slip speed v_sx of the contact point.
//   mu is odd and smooth in v_sx. Fig. 4 is Adams' STEP-based friction curve, so it is built from
//   Adams' cubic STEP (zero slope at both ends):
//     |v| <= v_mus:          mu = STEP(v, -v_mus, -mu_s, +v_mus, +mu_s)   (through 0, slope 1.5·mu_s/v_mus)
//     v_mus <= |v| <= v_mud: mu = sign(v)·STEP(|v|, v_mus, mu_s, v_mud, mu_d)
//     |v| >= v_mud:          mu = sign(v)·mu_d
//   It is C¹ everywhere (the pieces meet with zero slope at ±v_mus and ±v_mud).
// - Lateral (eq. 2): F_y = -mu_s·F_z·(1 - exp(-k_alpha·|alpha| / (mu_s·F_z)))·sign(alpha). Printed,
//   the exponent is k_alpha·|alpha| with k_alpha in N/deg, which is not dimensionless. Dividing by the
//   saturation force mu_s·F_z makes it so and gives k_alpha its name's meaning: the initial cornering
//   stiffness dF_y/dalpha at alpha = 0 is k_alpha [N/rad], and F_y saturates at mu_s·F_z.
//   The slip angle is alpha = atan(v_y / sqrt(v_x² + v0²)) with v0 the tire's standstill speed: the
//   usual atan(v_y/|v_x|) when rolling, and a smooth lateral damping (k_alpha/v0) at standstill.
// - Rolling resistance (eq. 7): M_y = f_v·F_z·R, opposing the rolling; its direction fades in over
//   the standstill speed, M_y·w/sqrt(w² + v0²) with w = Omega·R, so it does not chatter at rest.
// Table II's lateral stiffness k_y enters none of the paper's equations and is not used.
// A brush tire set (TireModel::Brush) keeps the vertical spring and the rolling resistance here and
// takes F_x, F_y from tire_brush.h; longitudinalForce() and lateralForce() are the paper's law only.

#include "vehicle/vehicle_spec.h"

namespace ridersim::vehicle {

/// Adams' STEP: h0 for x <= x0, h1 for x >= x1, and the cubic h0 + (h1 - h0)·s²(3 - 2s),
/// s = (x - x0)/(x1 - x0), in between.
double cubicStep(double x, double x0, double h0, double x1, double h1);

/// Which dissipative parts of the tire law act (all on for a normal run). Switching them off leaves a
/// conservative vertical spring (energy tests).
struct TireSwitches {
  bool verticalDamping = true;    ///< c_z
  bool friction = true;           ///< longitudinal and lateral forces
  bool rollingResistance = true;  ///< M_y
};

class TireLaw {
 public:
  TireLaw(const TireSpec& spec, double wheelRadius, const TireSwitches& switches = {});

  const TireSpec& spec() const { return spec_; }
  const TireSwitches& switches() const { return switches_; }
  double wheelRadius() const { return radius_; }

  /// F_z [N] >= 0 for a deflection [m] and deflection rate [m/s] (positive while compressing).
  double normalForce(double deflection, double deflectionRate) const;
  /// The deflection [m] at which the spring alone carries `normalForce` [N]: (F_z/k_z)^(1/theta).
  double staticDeflection(double normalForce) const;
  /// Energy [J] stored in the spring at `deflection` [m]: k_z·d^(theta+1)/(theta+1).
  double springEnergy(double deflection) const;

  /// mu(v_sx), odd in the slip speed [m/s] (Fig. 4, built as described above).
  double frictionCoefficient(double slipSpeed) const;
  /// Longitudinal force [N] on the wheel along its heading: -mu(v_sx)·F_z.
  double longitudinalForce(double slipSpeed, double normalForce) const;

  /// alpha [rad] from the contact's lateral slip speed and the wheel centre's forward speed [m/s].
  double slipAngle(double lateralSpeed, double forwardSpeed) const;
  /// Lateral force [N] on the wheel along its lateral axis (eq. 2 as read above).
  double lateralForce(double slipAngle, double normalForce) const;

  /// Rolling-resistance moment [N·m] about the axle, signed like the rolling surface speed
  /// w = Omega·R [m/s] (the wheel receives it with the opposite sign).
  double rollingMoment(double normalForce, double rollingSpeed) const;

  /// The slip damping dF_x/dv_sx [N·s/m] at zero slip for a load F_z: 1.5·mu_s·F_z/v_mus; for a brush
  /// tire set (tire_brush.h) its contact damping c.
  double slipDamping(double normalForce) const;
  /// The same about the axle [N·m·s/rad] for a rolling radius R_e [m]: slipDamping·R_e².
  double spinDamping(double normalForce, double rollingRadius) const;
  /// The rolling resistance's viscous part about the axle [N·m·s/rad] at standstill, dM_y/dOmega =
  /// f_v·F_z·R·R_e/v0 (rollingMoment's slope at zero speed): a standing wheel's spin is damped by it
  /// and by the slip at once.
  double rollingDamping(double normalForce, double rollingRadius) const;
  /// The longitudinal spring [N/m] a standing tire has for a load F_z: none for the paper's law (it
  /// creeps), C_kappa/sigma_kappa for a brush tire set.
  double standstillStiffness(double normalForce) const;

 private:
  TireSpec spec_;
  double radius_;
  TireSwitches switches_;
};

}  // namespace ridersim::vehicle

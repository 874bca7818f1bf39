#pragma once
// The tire of one wheel on flat ground (the plane y = 0 of Ground) as a Simbody force element, using
// TireLaw (tire_law.h) for the paper's eqs. 1-7.
//
// Contact geometry, all in Ground: the wheel's spin axis is a (the wheel body's z axis); the lowest
// point of its undeformed rim is P = C + R·d with d = unit(-Y + a_y·a) (straight down, projected into
// the wheel plane). The deflection is d = -P_y. The contact point Q is P lifted onto the ground
// (Q = P + d·Y), a point of the wheel body; all forces act on the wheel there. The heading is
// e_x = unit(Y × a) (forward for a wheel whose axis points right) and the lateral axis e_y = e_x × Y.
// Slip speeds are the velocity of the wheel's material point at Q along e_x (v_sx) and e_y, so the
// effective rolling radius is the loaded one, R - d. The forward speed in the slip angle is the wheel
// centre's velocity along e_x. The rolling surface speed w is the wheel's absolute spin about -a times R.

#include "core/simbody.h"
#include "vehicle/tire_law.h"

namespace ridersim {

/// What the tire does at one instant: kinematics and the forces it applies to the wheel.
struct TireContact {
  bool touching = false;
  SimTK::Vec3 point{0};            ///< Q, on the ground [m, Ground]
  SimTK::Vec3 stationOnWheel{0};   ///< Q in the wheel's body frame [m]
  SimTK::Vec3 heading{1, 0, 0};    ///< e_x [Ground]
  SimTK::Vec3 lateral{0, 0, 1};    ///< e_y [Ground]
  double deflection = 0;           ///< [m]
  double deflectionRate = 0;       ///< [m/s], positive while compressing
  double slipSpeed = 0;            ///< v_sx [m/s]
  double lateralSlipSpeed = 0;     ///< [m/s]
  double forwardSpeed = 0;         ///< wheel centre along e_x [m/s]
  double slipAngle = 0;            ///< alpha [rad]
  double rollingSpeed = 0;         ///< w = Omega·R [m/s]
  double normalForce = 0;          ///< F_z [N], along +Y
  double longitudinalForce = 0;    ///< F_x [N], along e_x
  double lateralForce = 0;         ///< F_y [N], along e_y
  double rollingMoment = 0;        ///< M_y [N·m], signed like the rolling (applied opposite)

  /// The force on the wheel at Q [N, Ground].
  SimTK::Vec3 force() const;
  /// The rolling-resistance torque on the wheel [N·m, Ground].
  SimTK::Vec3 torque(const SimTK::UnitVec3& spinAxis) const;
};

/// The tire force element of one wheel. A Simbody handle: no data of its own, copies share the element.
class TireForce : public SimTK::Force::Custom {
 public:
  TireForce() = default;
  /// `wheel` spins about its body z axis; `law` holds the tire set, wheel radius and switches.
  /// `spinScale`: the true wheel's spin relative to the chassis per unit of the wheel body's (1 unless
  /// the body also stands for the rotor: vehicle_model.h, ReducedDrivetrain, where it is 1/s). The
  /// contact's velocity and the rolling speed use the true wheel's spin, and the force's moment about
  /// the axle does its virtual work on that spin (a mobility force corrects the body's share).
  TireForce(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& wheel, const TireLaw& law,
            double spinScale = 1);

  /// The contact at `state` (realized to Stage::Velocity).
  TireContact contact(const SimTK::State& state) const;
  const TireLaw& law() const;

  class Implementation;

 private:
  const Implementation& impl() const;
};

}  // namespace ridersim

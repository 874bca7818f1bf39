#pragma once
// The vehicle of the paper's sections II-III as Simbody bodies, joints, constraints and forces.
//
// Bodies (all frames parallel to the vehicle frame in the nominal pose, x forward, y up, z right):
// - chassis: MobilizedBody::Free from Ground, origin on the axle midway between the wheels. Base,
//   platform and handlebar column as one rigid body with the mass properties of
//   chassis_mass_properties.h.
// - wheels: MobilizedBody::Pin in the chassis at (0, 0, ±track/2), the joint angle positive for
//   forward rolling relative to the chassis (a rotation about -z).
// - rotors: by default (GearConstraint::ReducedInertia) no bodies of their own: each wheel body stands
//   exactly for its wheel and rotor together (ReducedDrivetrain below) and the rotor's mass and
//   transverse inertia stay in the chassis. With a gear constraint: MobilizedBody::Pin in the chassis,
//   parallel to the axle, angle positive forward: discs with the rotor's mass and spin inertia, taken
//   out of the chassis body. They are centred on the chassis'
//   COM, so chassis body + rotors have exactly the chassis' derived mass properties (the motors are in
//   the base, Fig. 2; their exact place changes the roll/yaw inertia by a few percent at most).
//   With zero rotor inertia there are no rotor bodies (Simbody refuses a massless body with inertia,
//   and a pin body with neither makes the mass matrix singular): the motor then acts on the wheel's
//   joint and the rotor's mass stays in the chassis.
// - drivetrain: gearbox and belt as one kinematic coupling rotor angle = N·wheel angle, N = tau_g·tau_b
//   (the paper's eq. 8 twice in series): exactly, in the reduced wheel body's inertia and spin scale,
//   or as a constraint between rotor and wheel pins, whose reactions reach the chassis through the joints.
// - forces: one TireForce per wheel, the two motors (MotorTorques).
// Gravity is the system's business (model/rig.h).

#include <memory>
#include <optional>
#include <string>

#include "core/simbody.h"
#include "vehicle/chassis_mass_properties.h"
#include "vehicle/gear_constraint.h"
#include "vehicle/motor_torques.h"
#include "core/side.h"
#include "vehicle/tire_force.h"
#include "vehicle/vehicle_sensors.h"
#include "vehicle/vehicle_spec.h"

namespace ridersim::vehicle {

/// The rotor folded exactly into its wheel. With the wheel spinning at q' and its rotor at N·q'
/// relative to the chassis (spin inertias J_w, J_r about parallel axes fixed in the chassis), their
/// kinetic energy is, with w the chassis' rate about the axle,
///     T = 1/2 J_w (w + q')² + 1/2 J_r (w + N q')²
///       = 1/2 (J_w + J_r) w² + (J_w + N J_r) w q' + 1/2 (J_w + N² J_r) q'².
/// One body spinning at s·q' with spin inertia J', plus J_c more on the chassis about the axle, has
/// the same T for every w and q' (and the same angular momentum along the axle, so the same gyroscopic
/// torques when the chassis turns) when
///     s = (J_w + N² J_r) / (J_w + N J_r),   J' = (J_w + N J_r)² / (J_w + N² J_r),   J_c = J_w + J_r - J'
/// (J_c >= 0 by Cauchy-Schwarz). Both bodies are axisymmetric, so nothing else in T changes; the rotor's
/// mass and transverse inertia stay on the chassis. Folding the rotor into the wheel at N² J_r instead
/// gets the cross term wrong (N² J_r instead of N J_r: the chassis would feel the rotor N times over).
/// Forces keep their virtual work: the motor's shaft turns at N/s per unit of the body's coordinate,
/// and the tire acts on the true wheel, which spins at 1/s of the body's rate (vehicle/tire_force.h).
struct ReducedDrivetrain {
  double spinScale = 1;     ///< s: the body's spin rate per true wheel spin rate
  double spinInertia = 0;   ///< J' [kg·m²]
  double chassisInertia = 0;  ///< J_c - J_r [kg·m²]: added to the chassis (which already holds its rotor)

  static ReducedDrivetrain of(double wheelSpin, double rotorSpin, double gearRatio);
};

struct VehicleModelOptions {
  std::string tireSet;     ///< a set of bodies/vehicle.yaml `tires.sets`; empty = the file's default
  /// Replaces the named set entirely when given (studies and tests of modified tires).
  std::optional<TireSpec> tireOverride;
  TireSwitches tireSwitches;
  GearConstraint gear = GearConstraint::CoordinateCoupler;  ///< how a rotor is coupled to its wheel
  bool rotorBodies = true;  ///< false: treat the rotors as massless whatever the spec says
  /// The surface the wheels roll on; null: flat ground with the tire set's friction.
  std::shared_ptr<const ground::GroundProfile> ground;
};

class VehicleModel {
 public:
  VehicleModel(const VehicleSpec& spec, SimTK::SimbodyMatterSubsystem& matter,
               SimTK::GeneralForceSubsystem& forces, const VehicleModelOptions& options = {});

  const VehicleSpec& spec() const { return spec_; }
  const ChassisMassProperties& chassisMassProperties() const { return chassisMass_; }
  double gearRatio() const { return spec_.transmission.totalRatio(); }

  const SimTK::MobilizedBody::Free& chassis() const { return chassis_; }
  /// The chassis as a parent for bodies attached to it (a driver).
  SimTK::MobilizedBody::Free& updChassis() { return chassis_; }
  const SimTK::MobilizedBody::Pin& wheel(Side side) const { return wheels_[sideIndex(side)]; }
  bool hasRotorBodies() const { return hasRotors_; }
  /// Whether the rotors' spin inertia is in the model at all: as rotor bodies or in the reduced wheels.
  bool modelsRotorInertia() const { return hasRotors_ || reduced_.spinScale != 1; }
  /// The wheel body's spin per true wheel spin: s with GearConstraint::ReducedInertia, else 1. A wheel
  /// body's coordinate and speed are s times the wheel's angle and spin relative to the chassis.
  double wheelSpinScale() const { return reduced_.spinScale; }
  /// What the reduced drivetrain adds to the chassis' inertia about the axle per wheel [kg·m²] (0 otherwise).
  double reducedChassisInertia() const { return reduced_.chassisInertia; }
  /// The rotor body of one motor; throws std::logic_error if the model has none.
  const SimTK::MobilizedBody::Pin& rotor(Side side) const;
  const SimTK::Constraint& gear(Side side) const { return gears_[sideIndex(side)]; }

  const TireForce& tire(Side side) const { return tires_[sideIndex(side)]; }
  /// The surface the wheels roll on (flat unless the options named one).
  const ground::GroundProfile& ground() const { return *ground_; }
  const TireLaw& tireLaw() const { return tires_[0].law(); }
  const MotorTorques& motors() const { return motors_; }
  const VehicleSensors& sensors() const { return *sensors_; }

  // ----- where a driver attaches (chassis body frame = vehicle frame, metres) -----
  /// The standing surface: origin on top of the platform above the axle midpoint, axes of the chassis.
  SimTK::Transform platformStance() const;
  /// Centre of one handlebar grip.
  SimTK::Vec3 gripStation(Side side) const;
  /// Where the IMU sits on the handlebar column.
  SimTK::Vec3 imuStation() const;

 private:
  void addWheelsAndDrivetrain(SimTK::SimbodyMatterSubsystem& matter, const VehicleModelOptions& options);
  void addDecorations();

  VehicleSpec spec_;
  ChassisMassProperties chassisMass_;
  SimTK::MobilizedBody::Free chassis_;
  SimTK::MobilizedBody::Pin wheels_[2];
  SimTK::MobilizedBody::Pin rotors_[2];
  bool hasRotors_ = false;
  ReducedDrivetrain reduced_;
  SimTK::Constraint gears_[2];
  TireForce tires_[2];
  std::shared_ptr<const ground::GroundProfile> ground_;
  MotorTorques motors_;
  std::optional<VehicleSensors> sensors_;
};

}  // namespace ridersim::vehicle

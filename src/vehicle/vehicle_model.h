#pragma once
// The vehicle of the paper's sections II-III as Simbody bodies, joints, constraints and forces.
//
// Bodies (all frames parallel to the vehicle frame in the nominal pose, x forward, y up, z right):
// - chassis: MobilizedBody::Free from Ground, origin on the axle midway between the wheels. Base,
//   platform and handlebar column as one rigid body with the mass properties of
//   chassis_mass_properties.h.
// - wheels: MobilizedBody::Pin in the chassis at (0, 0, ±track/2), the joint angle positive for
//   forward rolling relative to the chassis (a rotation about -z).
// - rotors: MobilizedBody::Pin in the chassis, parallel to the axle, angle positive forward: discs with
//   the rotor's mass and spin inertia, taken out of the chassis body. They are centred on the chassis'
//   COM, so chassis body + rotors have exactly the chassis' derived mass properties (the motors are in
//   the base, Fig. 2; their exact place changes the roll/yaw inertia by a few percent at most).
//   With zero rotor inertia there are no rotor bodies (Simbody refuses a massless body with inertia,
//   and a pin body with neither makes the mass matrix singular): the motor then acts on the wheel's
//   joint and the rotor's mass stays in the chassis.
// - drivetrain: gearbox and belt as one kinematic coupling rotor angle = N·wheel angle, N = tau_g·tau_b
//   (the paper's eq. 8 twice in series). Its reactions reach the chassis through the joints.
// - forces: one TireForce per wheel, the two motors (MotorTorques).
// Gravity is the system's business (model/rig.h).

#include <optional>
#include <string>

#include "core/simbody.h"
#include "vehicle/chassis_mass_properties.h"
#include "vehicle/motor_torques.h"
#include "vehicle/side.h"
#include "vehicle/tire_force.h"
#include "vehicle/vehicle_sensors.h"
#include "vehicle/vehicle_spec.h"

namespace ridersim {

/// The Simbody constraint that couples rotor and wheel.
enum class GearConstraint {
  CoordinateCoupler,  ///< holonomic q_rotor - N·q_wheel = 0: the angles stay exactly in ratio
  SpeedCoupler,       ///< nonholonomic u_rotor - N·u_wheel = 0: angles may drift by the integration error
  Nonholonomic,       ///< the same as our own GearCoupling (vehicle/gear_coupling.h): cheaper per realization
};

struct VehicleModelOptions {
  std::string tireSet;     ///< a set of bodies/vehicle.yaml `tires.sets`; empty = the file's default
  /// Replaces the named set entirely when given (studies and tests of modified tires).
  std::optional<TireSpec> tireOverride;
  TireSwitches tireSwitches;
  GearConstraint gear = GearConstraint::CoordinateCoupler;
  bool rotorBodies = true;  ///< false: treat the rotors as massless whatever the spec says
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
  /// The rotor body of one motor; throws std::logic_error if the model has none.
  const SimTK::MobilizedBody::Pin& rotor(Side side) const;
  const SimTK::Constraint& gear(Side side) const { return gears_[sideIndex(side)]; }

  const TireForce& tire(Side side) const { return tires_[sideIndex(side)]; }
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
  SimTK::Constraint gears_[2];
  TireForce tires_[2];
  MotorTorques motors_;
  std::optional<VehicleSensors> sensors_;
};

}  // namespace ridersim

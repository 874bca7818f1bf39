#pragma once
// VehicleSpec: every parameter of the self-balancing vehicle, in SI units.
//
// Plain data: it is filled by loadVehicleSpec() (vehicle_loader.h) from bodies/vehicle.yaml and read by
// the controller design and the multibody model. Frames: x forward, y up, z to the driver's right;
// "vehicle frame" = origin on the wheel axle midway between the wheels, chassis upright.

#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/named_enum.h"

namespace ridersim::vehicle {

/// One DC motor (paper, Table I), seen as an ideal torque generator between rotor and chassis.
struct MotorSpec {
  double ratedPower = 0;    ///< [W]
  double ratedTorque = 0;   ///< [N·m] continuous
  double ratedSpeed = 0;    ///< [rad/s] at the motor shaft; also the speed limit
  double peakTorque = 0;    ///< [N·m] short-time limit the drive enforces
  double rotorInertia = 0;  ///< [kg·m²] rotor and gearbox input, about the motor shaft
  double rotorMass = 0;     ///< [kg] part of the chassis' mass (the motors are in the base)
  /// [rad/s] band below ratedSpeed over which the driving-direction torque limit falls from
  /// peakTorque to zero (the drive's speed limiter).
  double speedLimitTaper = 0;
};

/// Motor-to-wheel reduction (paper, Table I): rotor angle = gearbox·belt·wheel angle.
struct TransmissionSpec {
  double gearboxRatio = 0;  ///< tau_g
  double beltRatio = 0;     ///< tau_b
  double totalRatio() const { return gearboxRatio * beltRatio; }
};

/// One wheel with its tire (paper, Table IV).
struct WheelSpec {
  double mass = 0;              ///< [kg]
  double spinInertia = 0;       ///< [kg·m²] about the axle
  double diameterInertia = 0;   ///< [kg·m²] about a diameter through the wheel centre
  double radius = 0;            ///< [m] R
  double width = 0;             ///< [m] drawing only
};

/// Chassis and driver lumped into one rigid body (paper, Table IV), as the controller design sees them.
struct LumpedBodySpec {
  double mass = 0;          ///< [kg] M (wheels excluded)
  double inertia = 0;       ///< [kg·m²] J, pitch, about the lumped centre of mass
  double comAboveAxle = 0;  ///< [m] l
};

/// The driver as one rigid body (paper, section V).
struct DriverLumpSpec {
  double mass = 0;          ///< [kg] M_D
  double inertia = 0;       ///< [kg·m²] J_D, pitch, about the driver's centre of mass
  double comAboveAxle = 0;  ///< [m] height of the driver's centre of mass above the axle
  double rollInertia = 0;   ///< [kg·m²] about the forward (x) axis through the COM
  double yawInertia = 0;    ///< [kg·m²] about the vertical (y) axis through the COM
};

/// The vehicle's sensors (paper, section II).
struct SensorSpec {
  int encoderCountsPerRev = 0;  ///< counts per motor-shaft revolution; 0 = ideal encoder
};

/// Where things are on the vehicle, in the vehicle frame [m]. Not printed in the paper; every value's
/// origin is given in bodies/vehicle.yaml.
struct VehicleGeometry {
  double trackWidth = 0;            ///< wheel centre to wheel centre
  double platformTopAboveAxle = 0;  ///< height of the standing surface above the axle
  double platformLength = 0;        ///< along x
  double platformWidth = 0;         ///< along z
  double platformThickness = 0;
  double baseLength = 0, baseHeight = 0, baseWidth = 0;  ///< battery/motor box under the platform
  double gripForward = 0;           ///< handlebar grip centre, x
  double gripAboveAxle = 0;         ///< handlebar grip centre, y (the stem's nominal setting)
  /// Range of the adjustable stem: grip heights the driver model may choose (model/handlebar_stem.h).
  /// Equal to gripAboveAxle when the file gives no `stem` (a fixed column).
  double gripAboveAxleMin = 0, gripAboveAxleMax = 0;
  double gripHalfSpacing = 0;       ///< handlebar grip centre, |z|
  double columnDiameter = 0;        ///< handlebar column (drawing only)
  double imuAboveAxle = 0;          ///< IMU height on the handlebar column
};

/// How a tire set makes its longitudinal and lateral forces (the vertical spring and the rolling
/// resistance are the paper's in both).
enum class TireModel {
  PaperFriction,  ///< the paper's velocity-regularised friction law (eqs. 1-2, Fig. 4): tire_law.h
  Brush,          ///< a brush tire with a contact-deflection state (relaxation length): tire_brush.h
};

/// How the tire meets a ground whose overlap with the wheel falls apart into separate parts (a
/// wheel on a level with a kerb's corner pressing in ahead; tire_envelope.h, OverlapRegion).
enum class ContactParts {
  Joined,    ///< one contact for the whole overlap: a pneumatic tire's envelope (the default)
  Separate,  ///< a contact per part, as a rigid wheel's: the limit of a tire made stiff
};

/// One tire set: the paper's model (eqs. 1-7, Table II), or a brush tire on the paper's vertical spring.
struct TireSpec {
  std::string name;
  TireModel model = TireModel::PaperFriction;
  /// k_z in F_stiff = k_z·d^theta with d in metres [N/m^theta]. Table II gives it for d in mm; the
  /// loader converts with k_SI = k_mm·1000^theta.
  double verticalStiffness = 0;
  double verticalExponent = 0;      ///< theta
  double verticalDamping = 0;       ///< c_z [N·s/m]
  ContactParts contactParts = ContactParts::Joined;  ///< on a ground with separate overlaps
  double lateralStiffness = 0;      ///< k_y [N/m]
  double corneringCoefficient = 0;  ///< k_alpha [N/rad]
  double muStatic = 0;              ///< mu_s
  double muDynamic = 0;             ///< mu_d
  double vMuStatic = 0;             ///< slip speed where mu reaches mu_s [m/s]
  double vMuDynamic = 0;            ///< slip speed where mu has fallen to mu_d [m/s]
  double rollingResistance = 0;     ///< f_v
  /// [m/s] below this speed the slip angle fades out smoothly (and, unless rollingStandstillSpeed says
  /// otherwise, the rolling resistance's direction).
  double standstillSpeed = 0;
  /// [m/s] below this speed of the rolling surface the rolling resistance's direction fades out
  /// smoothly: its own, since below it the resistance is a viscous drag, f_v·F_z·R·w/v0, that lets an
  /// unpowered vehicle roll on where a tire's hysteresis would stop it (scenarios/homologation/README.md).
  double rollingStandstillSpeed = 0;

  // Brush tire (model Brush); the paper's friction keys above but mu_static are unused by it.
  double slipStiffnessPerLoad = 0;       ///< C_kappa / F_z: longitudinal slip stiffness per load [-]
  double corneringStiffnessPerLoad = 0;  ///< C_alpha / F_z: cornering stiffness per load [1/rad]
  double longitudinalRelaxation = 0;     ///< sigma_kappa [m]
  double lateralRelaxation = 0;          ///< sigma_alpha [m]
  double contactDampingPerLoad = 0;      ///< c / F_z: the contact's damping per newton of load [s/m]
};

struct VehicleSpec {
  std::string name;
  std::string sourceFile;   ///< the file it was loaded from
  double gravity = 0;       ///< [m/s²], acting along -y
  MotorSpec motor;
  TransmissionSpec transmission;
  WheelSpec wheel;
  LumpedBodySpec lumped;
  DriverLumpSpec driverLump;
  VehicleGeometry geometry;
  SensorSpec sensors;
  std::vector<TireSpec> tireSets;
  std::string defaultTireSet;

  /// The named tire set; throws InputError naming the known sets if there is none of that name.
  const TireSpec& tireSet(const std::string& name) const;
  const TireSpec& defaultTire() const { return tireSet(defaultTireSet); }
};

}  // namespace ridersim::vehicle

namespace ridersim {
template <>
struct EnumNames<vehicle::TireModel> {
  static constexpr std::array<std::pair<vehicle::TireModel, std::string_view>, 2> table{
      {{vehicle::TireModel::PaperFriction, "paper"}, {vehicle::TireModel::Brush, "brush"}}};
};
template <>
struct EnumNames<vehicle::ContactParts> {
  static constexpr std::array<std::pair<vehicle::ContactParts, std::string_view>, 2> table{
      {{vehicle::ContactParts::Joined, "joined"}, {vehicle::ContactParts::Separate, "separate"}}};
};
}  // namespace ridersim

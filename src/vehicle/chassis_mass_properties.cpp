#include "vehicle/chassis_mass_properties.h"

#include "vehicle/vehicle_spec.h"

namespace ridersim::vehicle {

ChassisMassProperties deriveChassisMassProperties(const VehicleSpec& spec) {
  const double M = spec.lumped.mass, J = spec.lumped.inertia, l = spec.lumped.comAboveAxle;
  const double mD = spec.driverLump.mass, JD = spec.driverLump.inertia;
  const double hD = spec.driverLump.comAboveAxle;

  ChassisMassProperties c;
  c.mass = M - mD;
  c.comAboveAxle = (M * l - mD * hD) / c.mass;
  c.pitchInertia = J - JD - mD * (hD - l) * (hD - l) - c.mass * (l - c.comAboveAxle) * (l - c.comAboveAxle);

  // Equivalent box: the pitch inertia split between length and height in the base's proportion.
  const double L2 = spec.geometry.baseLength * spec.geometry.baseLength;
  const double H2 = spec.geometry.baseHeight * spec.geometry.baseHeight;
  const double widthTerm = c.mass * spec.geometry.baseWidth * spec.geometry.baseWidth / 12.0;
  c.rollInertia = c.pitchInertia * H2 / (L2 + H2) + widthTerm;
  c.yawInertia = c.pitchInertia * L2 / (L2 + H2) + widthTerm;
  return c;
}

}  // namespace ridersim::vehicle

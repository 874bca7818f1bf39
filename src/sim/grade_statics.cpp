#include "sim/grade_statics.h"

#include <cmath>

namespace ridersim::sim {

double GradeStatics::torqueOn(double grade) const {
  const double beta = std::atan(grade);
  return weight * (loadedRadius * std::sin(beta) + rollingResistance * wheelRadius * std::cos(beta));
}

std::optional<double> GradeStatics::steepestGrade(double torque) const {
  // r·sin(beta) + f_v·R·cos(beta) = rho·sin(beta + phi) with rho = hypot(r, f_v·R), phi = atan2(f_v·R, r),
  // so the demand peaks at rho (beta = 90° - phi). A torque above W·rho would need sin(beta + phi) > 1:
  // no grade is too steep for it, and the vehicle's limit there is the tires' grip, not the drive.
  const double a = loadedRadius, b = rollingResistance * wheelRadius;
  const double rho = std::hypot(a, b), demand = torque / weight;
  if (demand >= rho) return std::nullopt;
  return std::tan(std::asin(demand / rho) - std::atan2(b, a));
}

}  // namespace ridersim::sim

#include "vehicle/tire_law.h"

#include <algorithm>
#include <cmath>

namespace ridersim::vehicle {

double cubicStep(double x, double x0, double h0, double x1, double h1) {
  if (x <= x0) return h0;
  if (x >= x1) return h1;
  const double s = (x - x0) / (x1 - x0);
  return h0 + (h1 - h0) * s * s * (3 - 2 * s);
}

TireLaw::TireLaw(const TireSpec& spec, double wheelRadius, const TireSwitches& switches)
    : spec_(spec), radius_(wheelRadius), switches_(switches) {}

double TireLaw::normalForce(double deflection, double deflectionRate) const {
  if (deflection <= 0) return 0;
  const double spring = spec_.verticalStiffness * std::pow(deflection, spec_.verticalExponent);
  const double damper = switches_.verticalDamping ? spec_.verticalDamping * deflectionRate : 0.0;
  return std::max(0.0, spring + damper);
}

double TireLaw::staticDeflection(double force) const {
  return force <= 0 ? 0.0 : std::pow(force / spec_.verticalStiffness, 1.0 / spec_.verticalExponent);
}

double TireLaw::springEnergy(double deflection) const {
  if (deflection <= 0) return 0;
  const double e = spec_.verticalExponent + 1;
  return spec_.verticalStiffness * std::pow(deflection, e) / e;
}

double TireLaw::frictionCoefficient(double slipSpeed) const {
  // Evaluated for |v| and signed afterwards, so that the curve is exactly odd in floating point.
  const double v = std::abs(slipSpeed);
  const double mu =
      v <= spec_.vMuStatic
          ? cubicStep(v, -spec_.vMuStatic, -spec_.muStatic, spec_.vMuStatic, spec_.muStatic)
          : cubicStep(v, spec_.vMuStatic, spec_.muStatic, spec_.vMuDynamic, spec_.muDynamic);
  return std::copysign(mu, slipSpeed);
}

double TireLaw::longitudinalForce(double slipSpeed, double force) const {
  if (!switches_.friction) return 0;
  return -frictionCoefficient(slipSpeed) * force;
}

double TireLaw::slipAngle(double lateralSpeed, double forwardSpeed) const {
  const double v0 = spec_.standstillSpeed;
  return std::atan(lateralSpeed / std::sqrt(forwardSpeed * forwardSpeed + v0 * v0));
}

double TireLaw::lateralForce(double alpha, double force) const {
  const double saturation = spec_.muStatic * force;
  if (!switches_.friction || saturation <= 0) return 0;
  const double fraction = 1 - std::exp(-spec_.corneringCoefficient * std::abs(alpha) / saturation);
  return -std::copysign(saturation * fraction, alpha);
}

double TireLaw::rollingMoment(double force, double rollingSpeed) const {
  if (!switches_.rollingResistance) return 0;
  const double v0 = spec_.rollingStandstillSpeed;
  const double direction = rollingSpeed / std::sqrt(rollingSpeed * rollingSpeed + v0 * v0);
  return spec_.rollingResistance * force * radius_ * direction;
}

double TireLaw::slipDamping(double force) const {
  if (spec_.model == TireModel::Brush) return spec_.contactDampingPerLoad * force;
  return 1.5 * spec_.muStatic * force / spec_.vMuStatic;
}

double TireLaw::spinDamping(double force, double Re) const {
  if (spec_.model == TireModel::Brush) return spec_.contactDampingPerLoad * force * Re * Re;
  // In the order the automatic step has always computed it: summary.json reports it to the last digit.
  return 1.5 * spec_.muStatic * force * Re * Re / spec_.vMuStatic;
}

double TireLaw::rollingDamping(double force, double Re) const {
  if (!switches_.rollingResistance) return 0;
  return spec_.rollingResistance * force * radius_ * Re / spec_.rollingStandstillSpeed;
}

double TireLaw::standstillStiffness(double force) const {
  if (spec_.model == TireModel::Brush) return spec_.slipStiffnessPerLoad * force / spec_.longitudinalRelaxation;
  return 0;
}

}  // namespace ridersim::vehicle

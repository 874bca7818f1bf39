#include "control/ground_speed_estimator.h"

#include <algorithm>
#include <cmath>

namespace ridersim::control {

double tyreSlipVelocity(double force, double speed, double slipStiffness) {
  return slipStiffness > 0 ? force * std::abs(speed) / slipStiffness : 0.0;
}

double tyreForce(double torque, double spinInertia, double angularAcceleration, double radius) {
  return (torque - spinInertia * angularAcceleration) / radius;
}

double wheelTrust(double relativeAcceleration, double trustAcceleration) {
  return std::clamp(1.0 - std::abs(relativeAcceleration) / trustAcceleration, 0.0, 1.0);
}

GroundSpeedEstimate nextGroundSpeed(const GroundSpeedEstimate& previous, double velocityIncrement,
                                    const std::array<WheelMotion, 2>& wheels, double crossover,
                                    double trustAcceleration, double dt) {
  double weight = 0, weighted = 0;
  for (const WheelMotion& w : wheels) {
    const double trust = wheelTrust(w.relativeAcceleration, trustAcceleration);
    weight += trust;
    weighted += trust * w.groundSpeed;
  }
  GroundSpeedEstimate e;
  e.speed = previous.speed + velocityIncrement;
  // The pull toward the trusted wheels, at the crossover rate scaled by how much they are trusted
  // (both fully: the full rate; neither: none).
  if (weight > 0) e.speed += crossover * dt * 0.5 * weight * (weighted / weight - e.speed);
  e.position = previous.position + 0.5 * (previous.speed + e.speed) * dt;
  return e;
}

}  // namespace ridersim::control

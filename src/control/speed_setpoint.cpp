#include "control/speed_setpoint.h"

#include <algorithm>
#include <cmath>

#include "control/paced_braking.h"
#include "control/profile_s_curve.h"

namespace ridersim::control {

SpeedSetpoint SpeedSetpoint::external(ReferenceProfile profile) {
  SpeedSetpoint s;
  s.profile_ = std::move(profile);
  return s;
}

SpeedSetpoint SpeedSetpoint::externalSCurve(ReferenceProfile profile, double jerk, double brakingPace) {
  SpeedSetpoint s = external(std::move(profile));
  if (jerk > 0) s.sCurve_ = std::make_shared<const ProfileSCurve>(s.profile_, jerk);
  if (brakingPace > 0)
    s.paced_ = std::make_shared<const PacedBraking>(s.profile_, brakingPace, s.sCurve_ ? s.sCurve_->window() : 0.0);
  return s;
}

SpeedSetpoint SpeedSetpoint::driverLean(const DriverLeanSetpoint& parameters) {
  SpeedSetpoint s;
  s.driverAssigned_ = true;
  s.lean_ = parameters;
  return s;
}

double leanAcceleration(const DriverLeanSetpoint& p, double pitch) {
  const double excess = std::abs(pitch) - p.deadBand;
  if (excess <= 0) return 0.0;
  const double a = p.gain * std::copysign(excess, pitch);
  return std::clamp(a, -p.maxAcceleration, p.maxAcceleration);
}

SpeedReference SpeedSetpoint::next(const SpeedReference& previous, double t, double pitch,
                                   double dt) const {
  SpeedReference r;
  if (!driverAssigned_) {
    if (sCurve_) {
      r = sCurve_->at(t);
    } else {
      r.speed = profile_.value(t);
      r.position = profile_.integral(t);
      r.acceleration = profile_.slope(t);
    }
    if (paced_) {
      // Each paced corner's spread ends in finite time (control/paced_braking.h), so once the
      // profile and its spreads have ended the reference is exactly at rest.
      const SpeedReference d = paced_->correction(t);
      r.speed += d.speed;
      r.position += d.position;
      r.acceleration += d.acceleration;
    }
    return r;
  }
  const double wanted = leanAcceleration(lean_, pitch);
  r.speed = std::clamp(previous.speed + wanted * dt, -lean_.maxReverseSpeed, lean_.maxSpeed);
  r.acceleration = (r.speed - previous.speed) / dt;
  r.position = previous.position + 0.5 * (previous.speed + r.speed) * dt;
  return r;
}

}  // namespace ridersim::control

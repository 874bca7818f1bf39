#include "control/yaw_loop.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ridersim::control {

double yawRateGain(const YawAxis& axis, double bandwidth) {
  if (axis.inertia <= 0 || axis.trackWidth <= 0) return 0;  // no yaw axis known: no yaw loop
  // I_eff·r' = (b/2R)·dC: dC = K_r·e gives r' = -(K_r·b/(2R·I_eff))·r, a pole at -w_r.
  return bandwidth * axis.inertia * 2 * axis.rollingRadius / axis.trackWidth;
}

double effectiveYawInertia(double yawInertia, double wheelSpinInertia, double trackWidth, double rollingRadius) {
  const double lever = trackWidth / (2 * rollingRadius);  // wheel spin rate per yaw rate
  return yawInertia + 2 * wheelSpinInertia * lever * lever;
}

double tippingAcceleration(double trackWidth, double comHeight, double gravity) {
  if (trackWidth <= 0 || comHeight <= 0) return 0;
  return gravity * 0.5 * trackWidth / comHeight;
}

double rolloverYawRate(double lateralAcceleration, double speed) {
  if (speed == 0) return std::numeric_limits<double>::infinity();
  return lateralAcceleration / std::abs(speed);
}

double yawLoopTorque(const YawLoopSettings& s, double rateGain, double yawRateRef, double yawRate, double dt,
                     double& headingError) {
  const double rateError = yawRateRef - yawRate;
  // The heading error is held within its limit (anti-windup): a heading lost past it (the rider
  // turned the vehicle by hand, a collision) is not driven back in one swing.
  headingError = std::clamp(headingError + rateError * dt, -s.headingErrorLimit, s.headingErrorLimit);
  return rateGain * (rateError + s.headingBandwidth * headingError);
}

}  // namespace ridersim::control

#include "control/torque_allocation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/side.h"

namespace ridersim::control {

std::array<double, 2> allocateWheelTorques(double balanceTorque, double differentialTorque, double maxWheelTorque) {
  const double C = std::clamp(balanceTorque, -2 * maxWheelTorque, 2 * maxWheelTorque);
  const double room = 2 * maxWheelTorque - std::abs(C);
  const double dC = std::clamp(differentialTorque, -room, room);
  std::array<double, 2> wheel{};
  wheel[sideIndex(Side::Left)] = 0.5 * (C - dC);
  wheel[sideIndex(Side::Right)] = 0.5 * (C + dC);
  return wheel;
}

std::array<double, 2> allocateOverGrip(const std::array<double, 2>& wheel, const std::array<double, 2>& share,
                                       double maxWheelTorque) {
  const int better = share[1] > share[0] ? 1 : 0, worse = 1 - better;
  std::array<double, 2> out{};
  out[worse] = share[worse] * wheel[worse];
  // What the worse wheel cannot pass and the better one can, it passes: the balance torque stays whole
  // as long as one wheel grips.
  out[better] = std::clamp(share[better] * wheel[better] + (share[better] - share[worse]) * wheel[worse],
                           -maxWheelTorque, maxWheelTorque);
  return out;
}

std::array<double, 2> capTurningTorques(const std::array<double, 2>& wheel, double rateGain, double yawRate,
                                        double maxYawRate) {
  if (rateGain <= 0 || !std::isfinite(maxYawRate)) return wheel;
  // The torque that drives r toward +r_max and toward -r_max at the loop's bandwidth, none once past it.
  const double towardPositive = std::max(0.0, rateGain * (maxYawRate - yawRate));
  const double towardNegative = std::max(0.0, rateGain * (maxYawRate + yawRate));
  std::array<double, 2> out{};
  // The right wheel's forward torque turns the vehicle toward +r (dC = right - left), the left's toward -r.
  const int right = sideIndex(Side::Right), left = sideIndex(Side::Left);
  out[right] = std::clamp(wheel[right], -towardNegative, towardPositive);
  out[left] = std::clamp(wheel[left], -towardPositive, towardNegative);
  return out;
}

}  // namespace ridersim::control

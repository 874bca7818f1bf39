#include "control/riderless_stop.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"

namespace ridersim::control {

namespace {
constexpr int kRampIntervals = 64;  // Simpson intervals over a full step (even)
constexpr int kTiltIterations = 6;  // a start too slow for the ramps: its tilt to 1e-5
}  // namespace

RiderlessStop::RiderlessStop(const PlanarParameters& p, const Shape& shape)
    : mass_(planarMass(p)), Mgl_(p.bodyMass * p.gravity * p.comHeight), R_(p.wheelRadius), shape_(shape) {}

double RiderlessStop::wheelAcceleration(const Pitch& p) const {
  const double s = std::sin(p.angle), M12 = mass_.M12(p.angle);
  return (Mgl_ * s + mass_.bodyCoupling * s * p.rate * p.rate - (mass_.M11 + M12) * p.acceleration) / (M12 + mass_.M22);
}

RiderlessStop::Pitch RiderlessStop::stepPitch(const Step& step, double u) const {
  const double w = units::kPi / shape_.ramp, d = step.to - step.from;
  return {step.from + 0.5 * d * (1 - std::cos(w * u)), 0.5 * d * w * std::sin(w * u), 0.5 * d * w * w * std::cos(w * u)};
}

double RiderlessStop::stepLoss(const Step& step, double u) const {
  u = std::clamp(u, 0.0, shape_.ramp);
  if (u <= 0) return 0;
  const int n = std::max(2, 2 * static_cast<int>(std::ceil(0.5 * kRampIntervals * u / shape_.ramp)));
  const double h = u / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double weight = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    sum += weight * wheelAcceleration(stepPitch(step, i * h));
  }
  return -sum * h / 3;
}

int RiderlessStop::returnSteps(double pitch, Step steps[2]) const {
  if (shape_.returnFraction <= 0) {
    steps[0] = {pitch, 0};
    return 1;
  }
  const double half = shape_.returnFraction * pitch;
  steps[0] = {pitch, half};
  steps[1] = {half, 0};
  return 2;
}

double RiderlessStop::rampsLoss(double pitch) const {
  Step back[2];
  double loss = stepLoss({0, pitch}, shape_.ramp);
  for (int i = 0, n = returnSteps(pitch, back); i < n; ++i) loss += stepLoss(back[i], shape_.ramp);
  return loss;
}

RiderlessStop::Plan RiderlessStop::plan(double v0) const {
  Plan p;
  p.speed = v0;
  if (v0 == 0) return p;
  const double omega0 = v0 / R_;
  const double full = v0 > 0 ? shape_.forwardPitch : -shape_.backwardPitch;
  const double ramps = rampsLoss(full);
  Step back[2];
  p.duration = (1 + returnSteps(full, back)) * shape_.ramp;  // the tilt, then the return's steps
  if (std::abs(omega0) <= std::abs(ramps)) {
    // The loss is nearly linear in the tilt (sin, and the cos of the coupling): a few fixed-point steps
    // from the linear guess (each contracts the error by about 2·(1 - loss/linear), 0.15 at 27°).
    p.pitch = full * omega0 / ramps;
    for (int i = 0; i < kTiltIterations && p.pitch != 0; ++i) p.pitch *= omega0 / rampsLoss(p.pitch);
    return p;
  }
  p.pitch = full;
  p.hold = (omega0 - ramps) / -wheelAcceleration({full, 0, 0});
  p.duration += p.hold;
  return p;
}

RiderlessStop::Pitch RiderlessStop::pitchAt(const Plan& plan, double tau) const {
  if (tau <= 0 || tau >= plan.duration) return {0, 0, 0};
  if (tau < shape_.ramp) return stepPitch({0, plan.pitch}, tau);
  double u = tau - shape_.ramp - plan.hold;
  if (u < 0) return {plan.pitch, 0, 0};
  Step back[2];
  const int n = returnSteps(plan.pitch, back);
  const int i = std::min(n - 1, static_cast<int>(u / shape_.ramp));
  return stepPitch(back[i], u - i * shape_.ramp);
}

double RiderlessStop::speedLost(const Plan& plan, double tau) const {
  double lost = stepLoss({0, plan.pitch}, tau);
  if (tau <= shape_.ramp) return lost;
  lost += -wheelAcceleration({plan.pitch, 0, 0}) * std::min(tau - shape_.ramp, plan.hold);
  double u = tau - shape_.ramp - plan.hold;
  Step back[2];
  for (int i = 0, n = returnSteps(plan.pitch, back); i < n && u > 0; ++i, u -= shape_.ramp) lost += stepLoss(back[i], u);
  return lost;
}

RiderlessStop::Point RiderlessStop::at(const Plan& plan, double tau) const {
  if (tau >= plan.duration) return {};
  const Pitch q = pitchAt(plan, tau);
  const double phiDD = wheelAcceleration(q);
  Point pt;
  pt.pitch = q.angle;
  pt.pitchRate = q.rate;
  pt.speed = plan.speed - R_ * speedLost(plan, std::max(tau, 0.0));
  pt.acceleration = R_ * phiDD;
  pt.torque = mass_.M12(q.angle) * q.acceleration + mass_.M22 * phiDD -
              mass_.bodyCoupling * std::sin(q.angle) * q.rate * q.rate;
  return pt;
}

double RiderlessStop::unpoweredSpeed(double speed, double pitch, double pitchRate) const {
  return speed + R_ * mass_.M12(pitch) * pitchRate / mass_.M22;
}

}  // namespace ridersim::control

#include "control/product_law.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "control/drive_cut.h"
#include "control/ground_speed_estimator.h"
#include "control/jerk_limited_reference.h"
#include "control/riderless_stop.h"
#include "control/sensor_noise.h"
#include "control/torque_allocation.h"
#include "control/traction_control.h"
#include "control/yaw_loop.h"
#include "core/side.h"
#include "core/units.h"

namespace ridersim::control {

namespace {
constexpr std::uint64_t kAccelerometerNoiseChannel = 3;  // after the IMU's three (balance_controller.cpp)
constexpr std::uint64_t kVerticalAccelerometerNoiseChannel = 4;

/// The riderless stop's sample: the reference, the planned pitch and pitch rate, the torque feedforward.
struct PlannedSample {
  SpeedReference ref;
  double pitch = 0, pitchRate = 0, torque = 0;
};

/// The vehicle alone after rider_absent follows its planned stop (riderless_stop.h) from the braking's
/// start. The stop is planned once, at that start, from where the vehicle is and how fast it goes
/// (the estimates: the rider's last push may have sped it up past the set-point), and kept in the
/// memory. The braking ends (Stopped) at the first sample after the plan where the speed estimate is
/// below the stop speed, and Stopped holds the position where the plan ended, upright.
PlannedSample plannedStop(const RiderlessStop& stop, ControllerMemoryValues& m, double t, double dt,
                          double stopSpeed, EventLog& log) {
  PlannedSample s;
  s.ref.position = m.positionReference;
  if (m.mode != ControllerMode::Braking) return s;
  ProductMemoryValues& p = m.product;
  if (!p.stopPlanned) {
    p.stopPlan = stop.plan(p.speedEstimate);
    p.stopPlanned = true;
    m.speedReference = p.speedEstimate;
    m.positionReference = p.positionEstimate;
  }
  const RiderlessStop::Plan& plan = p.stopPlan;
  const double tau = t - m.brakingStartTime;
  const RiderlessStop::Point at = stop.at(plan, tau);
  s.ref = {at.speed, m.positionReference + 0.5 * (m.speedReference + at.speed) * dt, at.acceleration};
  s.pitch = at.pitch;
  s.pitchRate = at.pitchRate;
  s.torque = at.torque;
  if (tau >= plan.duration - 1e-9 && std::abs(p.speedEstimate) < stopSpeed) {
    m.mode = ControllerMode::Stopped;
    m.stopTime = t;
    log.add(t, RunEventKind::Stopped, plan.speed,
            fmt::format("at rest ({:.3f} m/s estimated) after the riderless stop from {:.3f} m/s (held at {:.1f}°); "
                        "holding the position", p.speedEstimate, plan.speed, plan.pitch / units::kDegree));
  }
  return s;
}

}  // namespace

MotorCommands BalanceLaw::sampleProduct(const SensorReadings& in, ControllerMemoryValues& m, EventLog& log) const {
  const double t = in.time, dt = settings_.period(), R = settings_.rollingRadius;
  const ProductControllerSettings& ps = settings_.product;
  const auto k = static_cast<std::uint64_t>(std::llround(t / dt));
  const std::array<double, 4> z = measure(in, k);
  ProductMemoryValues& p = m.product;
  std::array<double, 2> omega{};  // absolute wheel speeds
  for (int i = 0; i < 2; ++i) omega[i] = in.wheelSpeed[i] + z[2];
  if (!p.started) {
    p.started = true;
    p.speedEstimate = 0.5 * R * (omega[0] + omega[1]);
    p.positionEstimate = R * z[1];
    p.accelerometerVelocity = in.accelerometerVelocity;
    p.accelerometerVerticalVelocity = in.accelerometerVerticalVelocity;
    p.wheelSpeed = omega;
  }
  const double dv = in.accelerometerVelocity - p.accelerometerVelocity +
                    ps.accelerometerNoise * dt * gaussianNoise(settings_.sensors.seed, k, kAccelerometerNoiseChannel);
  // Each wheel's torque over the last sample, as the law commanded it (dC = right - left), and the
  // slip its tyre needed to pass it: the wheel's reading less that slip is the speed over the ground.
  const double rightTorque = 0.5 * (m.totalTorque + m.differentialTorque);
  std::array<double, 2> lastTorque{};
  lastTorque[sideIndex(Side::Right)] = rightTorque;
  lastTorque[sideIndex(Side::Left)] = m.totalTorque - rightTorque;
  const double slipStiffness = ps.tyreSlipStiffnessPerLoad * settings_.staticWheelLoad;
  std::array<WheelMotion, 2> wheels;
  for (int i = 0; i < 2; ++i) {
    const double spinUp = (omega[i] - p.wheelSpeed[i]) / dt;
    const double force = tyreForce(lastTorque[i], settings_.wheelSpinInertia, spinUp, R);
    wheels[i] = {R * omega[i] - tyreSlipVelocity(force, p.speedEstimate, slipStiffness),
                 (R * (omega[i] - p.wheelSpeed[i]) - dv) / dt};
  }
  const GroundSpeedEstimate estimate = nextGroundSpeed({p.speedEstimate, p.positionEstimate}, dv, wheels,
                                                       ps.crossover, ps.trustAcceleration, dt);
  // The obstacle gate: a wheel accelerating against the vehicle by more than the estimator trusts is an
  // impact or a wheel leaving or meeting the ground, and the platform force it shakes is not a rider's
  // crouch (safety_detector.h); nor is what a jolt of the base itself shakes (the accelerometer's
  // vertical channel; product_settings.h, obstacleVerticalAcceleration).
  const double verticalAcceleration =
      (in.accelerometerVerticalVelocity - p.accelerometerVerticalVelocity) / dt +
      ps.accelerometerNoise * gaussianNoise(settings_.sensors.seed, k, kVerticalAccelerometerNoiseChannel);
  const bool wheelTransient = std::any_of(wheels.begin(), wheels.end(), [&](const WheelMotion& w) {
    return std::abs(w.relativeAcceleration) > ps.trustAcceleration;
  });
  const bool baseJolt =
      ps.obstacleVerticalAcceleration > 0 && std::abs(verticalAcceleration) > ps.obstacleVerticalAcceleration;
  if (wheelTransient || baseJolt) p.obstacleGateUntil = t + ps.obstacleGate;
  // Traction control's spin gate reads the relative acceleration low-passed (traction_control.h).
  for (int i = 0; i < 2; ++i)
    p.spinAcceleration[i] = filteredSpinAcceleration(p.spinAcceleration[i], wheels[i].relativeAcceleration,
                                                     ps.spinFilter, dt);
  p.speedEstimate = estimate.speed;
  p.positionEstimate = estimate.position;
  p.accelerometerVelocity = in.accelerometerVelocity;
  p.accelerometerVerticalVelocity = in.accelerometerVerticalVelocity;
  p.baseVerticalAcceleration = verticalAcceleration;
  p.wheelSpeed = omega;

  powerOffAfterControlledStop(m, t, log);
  if (m.mode != ControllerMode::Shutdown && m.riderless) {
    if (p.riderlessSince < 0) p.riderlessSince = m.feetOffSince >= 0 ? m.feetOffSince : t;  // from the last foot off
    // Not while the riderless vehicle still rolls or swings: unpowered it would roll away (drive_cut.h).
    const double unpowered = riderlessStop_ ? riderlessStop_->unpoweredSpeed(p.speedEstimate, z[0], z[2]) : p.speedEstimate;
    if (driveCutDue(ps, {t - p.riderlessSince, m.mode == ControllerMode::Stopped, z[0], z[2], unpowered})) {
      m.mode = ControllerMode::Shutdown;
      log.add(t, RunEventKind::PoweredOff, t - p.riderlessSince,
              fmt::format("drive cut: the motors are switched off {:.2f} s after the rider left", t - p.riderlessSince));
    }
  }
  if (m.mode == ControllerMode::Shutdown) {
    m.totalTorque = 0;
    m.differentialTorque = 0;
    return {};
  }

  const std::array<double, 4> zHat{z[0], p.positionEstimate / R, z[2], p.speedEstimate / R};
  const SpeedReference previous{m.speedReference, m.positionReference, m.accelerationReference};
  // After rider_absent the vehicle alone follows its planned stop, its own feedforward and pitch.
  const bool planned = riderlessStop_ && m.riderless && m.mode != ControllerMode::Riding;
  const PlannedSample stop =
      planned ? plannedStop(*riderlessStop_, m, t, dt, settings_.stopSpeed, log) : PlannedSample{};
  const SpeedReference target = planned ? stop.ref : nextReference(m, t, zHat, log);
  // A safety mode's braking or speed cap reaches the wheels jerk-limited; the rider's own set-point (a
  // lean's acceleration, continuous; an external profile) passes as the paper's law takes it, and so
  // does the planned stop, smooth by design.
  const bool ridersOwn = (m.mode == ControllerMode::Riding && !std::isfinite(m.speedCap)) || planned;
  SpeedReference ref = ridersOwn ? target : jerkLimited(previous, target, {ps.maxAcceleration, ps.jerkLimit}, dt);
  // The position reference leaks toward the estimate while the vehicle moves (positionLeak, header):
  // the distance a speed profile's ramp left behind is not caught up later as a speed overshoot. So
  // it is the integral of the reference speed from the last sample on (an external profile gives its
  // own integral since the start). Stopped holds its position, and so does a set-point at rest: there
  // is no ramp to forgive, and leaking toward a vehicle that a slope pulls downhill would let it creep
  // (3.4 cm/s on a 10 % grade) instead of holding it.
  const bool atRest = ref.speed == 0 && previous.speed == 0;
  if (ps.positionLeak > 0 && m.mode != ControllerMode::Stopped && !planned) {
    ref.position = previous.position + 0.5 * (previous.speed + ref.speed) * dt;
    if (!atRest) ref.position += (p.positionEstimate - ref.position) * dt / ps.positionLeak;
  }
  m.speedReference = ref.speed;
  m.positionReference = ref.position;
  m.accelerationReference = ref.acceleration;

  const std::array<double, 4> zRef{planned ? stop.pitch : m.pitchReference, ref.position / R, stop.pitchRate,
                                   ref.speed / R};
  // The vehicle alone (from both feet off, braking after rider_absent until the drive cut): its own
  // gains, if designed.
  const bool alone = m.riderless || m.feetOffSince >= 0;
  const std::array<double, 4>& G = settings_.riderlessGains && alone ? *settings_.riderlessGains : settings_.gains;
  double C = stop.torque;
  for (int i = 0; i < 4; ++i) C -= G[i] * (zHat[i] - zRef[i]);
  // The travel part (position and speed errors) saturated at what a speed error of maxSpeedError alone
  // asks (header, 3.), with the position reference moved to where it asks no more (back-calculation):
  // held still, the position error would wind up while saturated and roll the vehicle back to it after
  // the stop. C is unchanged, bit for bit, inside the bound. Not for the riderless vehicle's planned stop.
  if (ps.maxSpeedError > 0 && !planned) {
    const double speedPart = -G[3] * (zHat[3] - zRef[3]), travel = -G[1] * (zHat[1] - zRef[1]) + speedPart;
    const double bound = std::abs(G[3]) * ps.maxSpeedError / R;
    const double held = std::clamp(travel, -bound, bound);
    if (held != travel) {
      C += held - travel;
      // The position part that leaves `held`: -G_2·(x_hat - x_ref)/R = held - speedPart. Gains given
      // without position feedback (G_2 = 0) have no position error to wind up, and none to move.
      if (G[1] != 0) m.positionReference = p.positionEstimate + (held - speedPart) * R / G[1];
    }
  }
  // The yaw loop (yaw_loop.h), designed on this vehicle's yaw axis, and the torques shared balance first
  // (torque_allocation.h).
  const YawRates yaw = yawRates(in, m, k);
  const double rateGain = yawRateGain(settings_.yawAxis(), ps.yaw.bandwidth);
  const double dC = yawLoopTorque(ps.yaw, rateGain, yaw.reference, yaw.measured, dt, p.headingError);

  // Each wheel's traction share for the direction the split drives it, then the balance torque over the
  // wheels that grip (torque_allocation.h), then the slip damping.
  const TractionLimits limits{ps.slipRatioOnset, ps.slipRatioLimit, ps.slipRatioFloor, ps.spinAcceleration};
  const std::array<double, 2> split = allocateWheelTorques(C, dC, settings_.maxWheelTorque);
  std::array<double, 2> slip{}, share{};
  for (int i = 0; i < 2; ++i) {
    slip[i] = R * omega[i] - p.speedEstimate;
    TractionLimits wheel = limits;
    wheel.spinAcceleration = spinAccelerationLimit(ps.spinAcceleration, ps.spinFreeWheelShare, lastTorque[i],
                                                   settings_.wheelSpinInertia, R);
    share[i] = tractionShare(wheel, slip[i], p.speedEstimate, p.spinAcceleration[i], split[i] < 0 ? -1.0 : 1.0);
  }
  const std::array<double, 2> drive = ps.balanceOverGrip ? allocateOverGrip(split, share, settings_.maxWheelTorque)
                                                           : std::array<double, 2>{share[0] * split[0], share[1] * split[1]};
  std::array<double, 2> wheelTorque{};
  for (int i = 0; i < 2; ++i) wheelTorque[i] = drive[i] - 0.5 * ps.slipGain * slip[i] / R;
  // Each wheel within the yaw rate it would drive alone on the ground: the roll-over limit
  // (torque_allocation.h, capTurningTorques).
  if (ps.yaw.rolloverShare > 0 && settings_.tippingAcceleration > 0)
    wheelTorque = capTurningTorques(wheelTorque, rateGain, yaw.measured,
                                    rolloverYawRate(ps.yaw.rolloverShare * settings_.tippingAcceleration,
                                                    p.speedEstimate));
  MotorCommands out;
  for (int i = 0; i < 2; ++i) out.shaftTorque[i] = wheelTorque[i] / gearRatio_;
  m.totalTorque = wheelTorque[0] + wheelTorque[1];
  m.differentialTorque = wheelTorque[sideIndex(Side::Right)] - wheelTorque[sideIndex(Side::Left)];
  return out;
}

}  // namespace ridersim::control

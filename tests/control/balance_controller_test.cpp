// BalanceController, the law's Simbody adapter, one sample at a time on the vehicle alone
// (bodies/vehicle.yaml, no driver, no scenario) with ideal sensors: it reads the pose the test sets
// through the vehicle's sensors, and the commanded motor torques are the paper's state feedback
// C = -G·(z - z_ref) (eqs. 18-20) split over the two motors as control/balance_controller.h defines it,
// limited at the motor's peak torque; in the safety state the speed reference, kept in the State
// between samples, ramps to zero at the braking deceleration and stays there. (The law alone, on
// fixed readings: balance_law_test.cpp.)
//
// Every expected value is written out from the law's definition and the state the test sets, never
// read from a run.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>

#include "../support/vehicle_pose.h"
#include "control/balance_controller_handler.h"
#include "core/paths.h"
#include "model/rig.h"
#include "vehicle/vehicle_loader.h"

namespace ridersim {
namespace {

using test::setPose;
using test::VehiclePose;

// The external set-point of the tests (as scenario A's): hold 0 m/s for 1 s, then ramp at 1 m/s²
// (to 1.8 m/s, reached at 2.8 s).
constexpr double kHoldEnd = 1.0;  // [s]
constexpr double kRampRate = 1.0;  // [m/s²]

/// The vehicle alone with the controller's memory in its forces and a controller on it (not added to
/// the system: the tests call its samples). Settings: the paper's gains, a yaw gain, the loaded
/// rolling radius of the vehicle standing, the rest default (`adjust` may change them).
struct ControlledVehicle {
  std::unique_ptr<model::Rig> rig;
  std::optional<control::ControllerMemory> memory;
  control::BalanceControllerSettings controllerSettings;
  std::shared_ptr<control::EventLog> log = std::make_shared<control::EventLog>();
  std::unique_ptr<control::BalanceController> controller;
};

std::unique_ptr<ControlledVehicle> controlledVehicle(
    const std::function<void(control::BalanceControllerSettings&)>& adjust = {}) {
  auto v = std::make_unique<ControlledVehicle>();
  model::RigOptions options;
  options.lumpedDriver = false;
  v->rig = std::make_unique<model::Rig>(vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml")).spec, options);
  v->memory.emplace(v->rig->forces());
  const SimTK::State resting = v->rig->restingState(0);
  const vehicle::VehicleModel& vehicle = v->rig->vehicle();
  control::BalanceControllerSettings& cs = v->controllerSettings;
  cs.gains = {-6423, -709, -2215, -409};
  cs.yawGain = 20;
  const double wheelLoad = v->rig->totalMass(resting) * vehicle.spec().gravity / 2;
  cs.rollingRadius = vehicle.spec().wheel.radius - vehicle.tireLaw().staticDeflection(wheelLoad);
  if (adjust) adjust(cs);
  control::ReferenceProfile setpoint(0);
  setpoint.hold(kHoldEnd);
  setpoint.rampAtRate(1.8, kRampRate);
  v->controller = std::make_unique<control::BalanceController>(vehicle, *v->memory, cs, control::SpeedSetpoint::external(setpoint),
                                                      control::ReferenceProfile(0), v->log);
  return v;
}

/// Per-motor shaft torques [N·m].
struct MotorPair {
  double left = 0, right = 0;
};

/// The command of control/balance_controller.h written out: z = [theta, phi, theta', phi'] with the
/// absolute wheel angle phi = encoder wheel angle + theta (and its rate likewise),
/// z_ref = [0, x_ref/R_e, 0, v_ref/R_e], C = -G·(z - z_ref) the total wheel torque,
/// dC = K_yaw·(r_ref - r), and each motor's shaft gets half of C -/+ dC (left -, right +: turning
/// left needs the right wheel to push harder) through the gear ratio N.
MotorPair expectedCommands(const control::BalanceControllerSettings& cs, double gearRatio, const VehiclePose& p,
                           double xRef, double vRef, double yawRateRef) {
  const std::array<double, 4> z{p.pitch, p.wheelAngle + p.pitch, p.pitchRate, p.wheelRate + p.pitchRate};
  const std::array<double, 4> zRef{0, xRef / cs.rollingRadius, 0, vRef / cs.rollingRadius};
  double C = 0;
  for (int i = 0; i < 4; ++i) C -= cs.gains[i] * (z[i] - zRef[i]);
  const double dC = cs.yawGain * (yawRateRef - p.yawRate);
  return {0.5 * (C - dC) / gearRatio, 0.5 * (C + dC) / gearRatio};
}

TEST(BalanceController, TheSensorsReadThePoseTheTestsSet) {
  // The helper every test below relies on: if it set the wrong coordinates, each hand calculation
  // would be checked against a state other than the one it assumes.
  const auto run = controlledVehicle();
  const model::Rig& rig = *run->rig;
  SimTK::State s = run->rig->restingState(0);
  const VehiclePose pose{0.07, -0.3, 0.9, 2.5, 0.4};
  setPose(rig, s, pose);
  const vehicle::ImuReading imu = rig.vehicle().sensors().imu(s);
  EXPECT_NEAR(imu.pitch, pose.pitch, 1e-12);
  EXPECT_NEAR(imu.pitchRate, pose.pitchRate, 1e-12);
  EXPECT_NEAR(imu.yawRate, pose.yawRate, 1e-12);
  EXPECT_NEAR(imu.roll, 0, 1e-12);
  for (Side side : kBothSides) {
    const vehicle::EncoderReading e = rig.vehicle().sensors().encoder(s, side);
    EXPECT_NEAR(e.wheelAngle, pose.wheelAngle, 1e-12);
    EXPECT_NEAR(e.wheelSpeed, pose.wheelRate, 1e-12);
  }
}

TEST(BalanceController, RidingSampleCommandsTheStateFeedbackSplitOverTheMotors) {
  // Guards the adapter's wiring: each sensor into the law, each command onto its own motor.
  const auto run = controlledVehicle();
  const model::Rig& rig = *run->rig;
  const control::BalanceControllerSettings& cs = run->controllerSettings;
  const double N = rig.vehicle().gearRatio();
  // Every term of the law is exercised: each gain, a nonzero reference (x_ref, v_ref through R_e) and
  // the yaw term (no yaw rate is commanded, so dC = -K_yaw·r).
  ASSERT_GT(cs.yawGain, 0);
  ASSERT_GT(cs.rollingRadius, 0.9 * run->rig->vehicle().spec().wheel.radius);  // loaded radius: a few mm less
  ASSERT_LT(cs.rollingRadius, run->rig->vehicle().spec().wheel.radius);

  SimTK::State s = run->rig->restingState(0);
  const double t = 1.5;  // half a second into the ramp
  s.setTime(t);
  const VehiclePose pose{0.01, 0.05, 0.6, 2.4, 0.2};
  setPose(rig, s, pose);
  run->controller->sample(s);

  // The external profile at t: v = a·(t - 1 s), x = a·(t - 1 s)²/2.
  const double vRef = kRampRate * (t - kHoldEnd), xRef = 0.5 * kRampRate * (t - kHoldEnd) * (t - kHoldEnd);
  EXPECT_NEAR(run->memory->speedReference(s), vRef, 1e-12);
  EXPECT_NEAR(run->memory->positionReference(s), xRef, 1e-12);

  const MotorPair expected = expectedCommands(cs, N, pose, xRef, vRef, 0.0);
  const vehicle::MotorTorques& motors = rig.vehicle().motors();
  EXPECT_NEAR(motors.command(s, Side::Left), expected.left, 1e-9 * std::abs(expected.left));
  EXPECT_NEAR(motors.command(s, Side::Right), expected.right, 1e-9 * std::abs(expected.right));
  // Turning left (r > 0) with no yaw command: the differential torque turns it back right, so the
  // left motor pushes harder than the right.
  EXPECT_GT(expected.left, expected.right);
  // Below the peak torque and far from the rated speed, the drive applies what was commanded.
  const double peak = run->rig->vehicle().spec().motor.peakTorque;
  ASSERT_LT(std::max(std::abs(expected.left), std::abs(expected.right)), peak);
  for (Side side : kBothSides) {
    const vehicle::MotorOutput out = motors.output(s, side);
    EXPECT_FALSE(out.saturated());
    EXPECT_DOUBLE_EQ(out.applied, out.commanded);
  }
}

// A large lean asks for more than the motors have: each commands its half of the law, the drive
// applies the peak torque with the command's sign and reports the torque limit. The wheels stand
// still relative to the chassis, so the speed limit plays no part.
class SaturatingLean : public ::testing::TestWithParam<double> {};

TEST_P(SaturatingLean, CommandsTheLawAndAppliesThePeakTorque) {
  // Guards that the law's full command reaches the drive, which limits it.
  const auto run = controlledVehicle();
  const model::Rig& rig = *run->rig;
  const control::BalanceControllerSettings& cs = run->controllerSettings;
  const double N = rig.vehicle().gearRatio(), peak = run->rig->vehicle().spec().motor.peakTorque;
  const double pitch = GetParam();

  SimTK::State s = run->rig->restingState(0);
  s.setTime(0.5);  // holding still: x_ref = v_ref = 0
  setPose(rig, s, VehiclePose{pitch, 0, 0, 0, 0});
  run->controller->sample(s);

  // With only theta set, phi = theta too (the wheel turns with the chassis): each motor commands
  // -(G_theta + G_phi)·theta / (2N). The gains are negative (src/control/README.md), so a forward lean (theta > 0)
  // drives the wheels forward, under the falling mass.
  const double expected = -(cs.gains[0] + cs.gains[1]) * pitch / (2 * N);
  ASSERT_GT(std::abs(expected), peak);
  ASSERT_GT(expected * pitch, 0);
  for (Side side : kBothSides) {
    const vehicle::MotorOutput out = rig.vehicle().motors().output(s, side);
    EXPECT_NEAR(out.commanded, expected, 1e-9 * std::abs(expected));
    EXPECT_DOUBLE_EQ(out.applied, std::copysign(peak, pitch));
    EXPECT_TRUE(out.torqueLimited);
    EXPECT_FALSE(out.speedLimited);
  }
}

INSTANTIATE_TEST_SUITE_P(BalanceController, SaturatingLean, ::testing::Values(0.15, -0.15));

// Guards that each encoder is read: the law's phi is the mean of the two wheels, so turning the right
// wheel alone by delta (its rotor with it) moves C by -G_phi·delta/2 and each motor's command by a
// quarter of that over N.
TEST(BalanceController, BothEncodersEnterTheWheelAngle) {
  const auto run = controlledVehicle();
  const vehicle::VehicleModel& v = run->rig->vehicle();
  const double N = v.gearRatio(), delta = 0.2;  // [rad]
  SimTK::State s = run->rig->restingState(0);
  s.setTime(0.5);  // holding still: x_ref = v_ref = 0
  setPose(*run->rig, s, VehiclePose{0.01, 0, 0.3, 0, 0});
  run->controller->sample(s);
  const double before = v.motors().command(s, Side::Left);
  v.wheel(Side::Right).setOneQ(s, SimTK::MobilizerQIndex(0), v.wheelSpinScale() * (0.3 + delta));
  if (v.hasRotorBodies()) v.rotor(Side::Right).setOneQ(s, SimTK::MobilizerQIndex(0), N * (0.3 + delta));
  run->rig->system().realize(s, SimTK::Stage::Velocity);
  run->controller->sample(s);
  const double expected = -run->controllerSettings.gains[1] * delta / 2 / 2 / N;
  EXPECT_NEAR(v.motors().command(s, Side::Left) - before, expected, 1e-9);
}

// Braking: the speed reference comes down from where it was (v0) to zero at the braking deceleration a,
// towards zero from either side, easing off over the last T = 0.2 s (the release): the deceleration
// falls linearly from a to 0, so that phase loses a·T/2 of speed and covers a·T²/6. Before it, full
// deceleration for t1 = (|v0| - a·T/2)/a. The position reference integrates the speed reference.
// The vehicle stands still, so at the first sample at or past t1 + T braking ends: Stopped, logged
// once, and the position reference stays where the profile ended. A
// deceleration other than the default 1 m/s² shows that the settings' value is used.
class BrakingFrom : public ::testing::TestWithParam<double> {};

TEST_P(BrakingFrom, SpeedReferenceComesDownToZeroAtTheDecelerationEasesOffAndStops) {
  // Guards the memory's round trip through the State between samples (references, mode, the stop).
  const double a = 2.5, T = 0.2;  // [m/s²], [s]
  const auto run = controlledVehicle([&](control::BalanceControllerSettings& cs) {
    cs.brakingDeceleration = a;
    cs.brakingRelease = T;
  });
  ASSERT_DOUBLE_EQ(run->controllerSettings.brakingDeceleration, a);
  ASSERT_DOUBLE_EQ(run->controllerSettings.brakingRelease, T);
  const control::ControllerMemory& memory = *run->memory;

  const double v0 = GetParam(), sign = v0 > 0 ? 1.0 : -1.0, x0 = 3.0, t0 = 2.0;
  SimTK::State s = run->rig->restingState(0);
  s.setTime(t0);
  memory.setReference(s, v0, x0, 0);
  memory.startBraking(s);
  ASSERT_EQ(memory.mode(s), control::ControllerMode::Braking);

  const double t1 = (std::abs(v0) - a * T / 2) / a, stopAfter = t1 + T;
  const auto expectedSpeed = [&](double tau) {
    if (tau <= t1) return std::abs(v0) - a * tau;
    const double sigma = std::min(tau - t1, T);
    return a * T / 2 - a * (sigma - sigma * sigma / (2 * T));
  };
  const double h = run->controllerSettings.period();
  const int stopSample = static_cast<int>(std::ceil(stopAfter / h - 1e-9));
  double x = x0;  // the trapezoids of the expected speeds
  int stoppedSamples = 0;
  for (int j = 1; j * h < stopAfter + 0.1; ++j) {
    const double t = t0 + j * h, tau = j * h;
    s.setTime(t);
    run->controller->sample(s);
    const double v = memory.speedReference(s);
    EXPECT_NEAR(v, sign * expectedSpeed(tau), 1e-9) << "t = " << t;
    EXPECT_GE(v * sign, -1e-12) << "the reference reversed at t = " << t;
    const bool past = j >= stopSample;
    EXPECT_EQ(memory.mode(s), past ? control::ControllerMode::Stopped : control::ControllerMode::Braking) << "t = " << t;
    x += sign * 0.5 * (expectedSpeed(tau - h) + expectedSpeed(tau)) * h;
    if (j == stopSample - 1) {  // the whole profile, to the trapezoids' error
      const double covered = std::abs(v0) * t1 - a * t1 * t1 / 2 + a * T * T / 6;
      EXPECT_NEAR(memory.positionReference(s), x0 + sign * covered, 1e-5);
    }
    EXPECT_NEAR(memory.positionReference(s), x, 1e-9) << "t = " << t;  // held once stopped
    if (past) ++stoppedSamples;
  }
  ASSERT_GT(stoppedSamples, 3);  // it stayed stopped for several samples
  EXPECT_NEAR(memory.speedReference(s), 0, 1e-12);

  // The stop is logged once, at the first sample at or past the profile's end, with the speed braked from.
  int stops = 0;
  for (const control::RunEvent& e : run->log->events()) {
    if (e.kind != RunEventKind::Stopped) continue;
    ++stops;
    EXPECT_NEAR(e.time, t0 + stopSample * h, 1e-9);
    EXPECT_DOUBLE_EQ(e.value, v0);
  }
  EXPECT_EQ(stops, 1);
}

// A braked vehicle that still rolls when the speed reference has reached zero is not at rest: braking
// goes on until its measured speed (the encoders' wheel speed plus the pitch rate, times R_e) is below
// the stop speed, and only then does the controller log the stop and hold.
TEST(BalanceController, BrakingEndsOnlyWhenTheMeasuredSpeedIsBelowTheStopSpeed) {
  // Guards the measured speed the adapter hands the law (the encoders' wheel speed).
  const auto run = controlledVehicle([](control::BalanceControllerSettings& cs) { cs.stopSpeed = 0.05; });
  const control::ControllerMemory& memory = *run->memory;
  const double Re = run->controllerSettings.rollingRadius, h = run->controllerSettings.period();
  SimTK::State s = run->rig->restingState(0);
  s.setTime(1.0);
  memory.setReference(s, 0.2, 0, 0);
  memory.startBraking(s);  // 0.2 m/s at 1 m/s², all of it easing off (0.4 s < the 3 s release): 0.4 s
  const auto sampleAt = [&](double t, double speed) {
    s.setTime(t);
    setPose(*run->rig, s, VehiclePose{0, 0, 0, speed / Re, 0});
    run->controller->sample(s);
  };
  int j = 1;
  for (; j * h <= 0.5; ++j) sampleAt(1.0 + j * h, 0.06);  // past the profile's end, still at 0.06 m/s
  EXPECT_EQ(memory.mode(s), control::ControllerMode::Braking);
  EXPECT_NEAR(memory.speedReference(s), 0, 1e-12);
  EXPECT_EQ(run->log->first(RunEventKind::Stopped), nullptr);
  sampleAt(1.0 + j * h, 0.04);
  EXPECT_EQ(memory.mode(s), control::ControllerMode::Stopped);
  ASSERT_NE(run->log->first(RunEventKind::Stopped), nullptr);
  EXPECT_NEAR(run->log->first(RunEventKind::Stopped)->time, 1.0 + j * h, 1e-12);
}

// A speed cap (the torque headroom's action) while riding the external set-point: at 2 s the profile
// asks for 1.0 m/s and rises at 1 m/s²; capped at 0.5 m/s, the reference comes down from 1.0 m/s at the
// safety deceleration (1 m/s²), reaches the cap at 2.5 s and stays there, and the position reference
// integrates the capped speed (trapezoids of the 1 ms samples: exact for these piecewise-linear speeds).
TEST(BalanceController, ASpeedCapBringsTheReferenceDownToItAtTheSafetyDeceleration) {
  // Guards the speed cap, which the adapter reads from the State's memory.
  const auto run = controlledVehicle();
  const control::ControllerMemory& memory = *run->memory;
  const double h = run->controllerSettings.period(), cap = 0.5, t0 = 2.0, x0 = 0.5;
  SimTK::State s = run->rig->restingState(0);
  s.setTime(t0);
  memory.setReference(s, 1.0, x0, 1.0);
  memory.setSpeedCap(s, cap);
  for (int j = 1; j <= 1000; ++j) {
    const double t = t0 + j * h;
    s.setTime(t);
    run->controller->sample(s);
    const double tau = t - t0;
    EXPECT_NEAR(memory.speedReference(s), std::max(cap, 1.0 - tau), 1e-9) << "t = " << t;
    const double expectedX = tau <= 0.5 ? x0 + tau - 0.5 * tau * tau : x0 + 0.375 + cap * (tau - 0.5);
    EXPECT_NEAR(memory.positionReference(s), expectedX, 1e-9) << "t = " << t;
  }
  EXPECT_EQ(memory.mode(s), control::ControllerMode::Riding);
}

// Shutdown: no torque at all, whatever the state (the pitch limit has ended the balance).
TEST(BalanceController, ShutdownCommandsNoTorque) {
  // Guards that a shutdown leaves both motors at zero.
  const auto run = controlledVehicle();
  SimTK::State s = run->rig->restingState(0);
  s.setTime(0.5);
  setPose(*run->rig, s, VehiclePose{-0.3, -1.0, 0.2, 3.0, 0.1});
  run->memory->setMode(s, control::ControllerMode::Shutdown);
  run->controller->sample(s);
  for (Side side : kBothSides) EXPECT_EQ(run->rig->vehicle().motors().output(s, side).commanded, 0.0);
  EXPECT_EQ(run->memory->totalTorque(s), 0.0);
}

INSTANTIATE_TEST_SUITE_P(BalanceController, BrakingFrom, ::testing::Values(1.2, -0.6));

}  // namespace
}  // namespace ridersim

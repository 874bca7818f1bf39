// BalanceLaw on fixed sensor readings, no Simbody system (as Drake's FixValue tests feed a system's
// input ports): every expected torque is worked out by hand below from the law of
// control/balance_controller.h, C = -G·(z - z_ref), dC = K_yaw·(r_ref - r), left (C - dC)/2N,
// right (C + dC)/2N, with the paper's gains.

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "control/balance_controller.h"
#include "core/side.h"
#include "vehicle/motor_limits.h"

namespace ridersim {
namespace {

constexpr std::array<double, 4> kPaperGains{-6423, -709, -2215, -409};  // paper, eq. 20
constexpr double kRollingRadius = 0.2;  // R_e [m]
constexpr double kYawGain = 10;         // K_yaw [N·m·s/rad]
constexpr double kGearRatio = 11.8;     // N

control::BalanceControllerSettings lawSettings() {
  control::BalanceControllerSettings s;
  s.gains = kPaperGains;
  s.rollingRadius = kRollingRadius;
  s.yawGain = kYawGain;
  return s;
}

/// The law with an external speed profile (zero: standing still unless given) and no yaw command.
control::BalanceLaw makeLaw(control::BalanceControllerSettings s = lawSettings(), control::ReferenceProfile speed = control::ReferenceProfile(0)) {
  return control::BalanceLaw(s, control::SpeedSetpoint::external(speed), control::ReferenceProfile(0), kGearRatio);
}

control::SensorReadings still(double t) {
  control::SensorReadings in;
  in.time = t;
  return in;
}

double leftTorque(const control::MotorCommands& c) { return c.shaftTorque[sideIndex(Side::Left)]; }
double rightTorque(const control::MotorCommands& c) { return c.shaftTorque[sideIndex(Side::Right)]; }

// Guards the feedback itself: a flipped sign, a gain on the wrong state, phi taken relative to the
// chassis instead of absolute, or the yaw torque on the wrong motor each change these numbers.
TEST(BalanceLaw, RidingCommandIsMinusGTimesTheStateSplitOverTheMotors) {
  control::SensorReadings in = still(0.5);
  in.pitch = 0.01;
  in.pitchRate = 0.2;
  in.yawRate = 0.1;
  in.wheelAngle = {0.3, 0.5};  // mean 0.4 relative to the chassis
  in.wheelSpeed = {1.0, 1.4};  // mean 1.2
  control::ControllerMemoryValues m;
  control::EventLog log;
  const control::MotorCommands c = makeLaw().sample(in, m, log);

  // z = [0.01, 0.4 + 0.01, 0.2, 1.2 + 0.2]; z_ref = 0 (standing still).
  // C = 6423·0.01 + 709·0.41 + 2215·0.2 + 409·1.4 = 64.23 + 290.69 + 443 + 572.6 = 1370.52 N·m;
  // dC = 10·(0 - 0.1) = -1 N·m: turning left uncommanded, the left motor pushes harder.
  EXPECT_NEAR(m.totalTorque, 1370.52, 1e-9);
  EXPECT_NEAR(m.differentialTorque, -1.0, 1e-12);
  EXPECT_NEAR(leftTorque(c), 0.5 * 1371.52 / 11.8, 1e-9);
  EXPECT_NEAR(rightTorque(c), 0.5 * 1369.52 / 11.8, 1e-9);
  EXPECT_EQ(m.mode, control::ControllerMode::Riding);
  EXPECT_TRUE(log.events().empty());
}

// Guards the set-point tracking term: z_ref's position and speed through R_e, and the pitch reference
// of a speed limiter's tilt-back. A reference dropped, or divided by the wrong radius, changes C.
TEST(BalanceLaw, TracksTheSpeedProfilesPositionAndSpeedAndThePitchReference) {
  control::ReferenceProfile speed(0);
  speed.rampOver(1.0, 1.0);  // v = t, x = t²/2 over the first second
  control::ControllerMemoryValues m;
  m.pitchReference = 0.02;
  control::EventLog log;
  makeLaw(lawSettings(), speed).sample(still(0.5), m, log);  // the vehicle stands upright, wheels still
  EXPECT_DOUBLE_EQ(m.speedReference, 0.5);
  EXPECT_DOUBLE_EQ(m.positionReference, 0.125);
  EXPECT_DOUBLE_EQ(m.accelerationReference, 1.0);
  // z = 0, z_ref = [0.02, 0.125/0.2, 0, 0.5/0.2]: C = G·z_ref = -6423·0.02 - 709·0.625 - 409·2.5
  //   = -128.46 - 443.125 - 1022.5 = -1594.085 N·m (the wheels roll forward, under a chassis that
  //   is to lean back).
  EXPECT_NEAR(m.totalTorque, -1594.085, 1e-9);
}

// Guards the motors' limit on the law's command: the law asks for its full torque (it does not clip
// it itself), the drive lets through the peak with the command's sign and reports it.
TEST(BalanceLaw, ALargeLeanAsksMoreThanThePeakAndTheDriveSaturates) {
  vehicle::MotorSpec motor;
  motor.peakTorque = 20;
  motor.ratedSpeed = 300;
  motor.speedLimitTaper = 30;
  for (double pitch : {0.15, -0.15}) {
    control::SensorReadings in = still(0.5);
    in.pitch = pitch;  // the wheels turn with the chassis: phi = theta
    control::ControllerMemoryValues m;
    control::EventLog log;
    const control::MotorCommands c = makeLaw().sample(in, m, log);
    // Each motor: (6423 + 709)·0.15 / (2·11.8) = 45.32 N·m, more than the 20 N·m peak.
    const double expected = 7132 * pitch / (2 * 11.8);
    for (double command : {leftTorque(c), rightTorque(c)}) {
      EXPECT_NEAR(command, expected, 1e-9);
      const vehicle::MotorOutput out = vehicle::limitMotorTorque(motor, command, 0);
      EXPECT_DOUBLE_EQ(out.applied, std::copysign(20.0, pitch));
      EXPECT_TRUE(out.torqueLimited);
    }
  }
}

// Guards the riderless mode: once the rider detection has found nobody, the second gain set is used.
TEST(BalanceLaw, RiderlessUsesTheVehicleAlonesGains) {
  control::BalanceControllerSettings s = lawSettings();
  s.riderlessGains = std::array<double, 4>{-600, -70, -200, -40};
  control::SensorReadings in = still(0.5);
  in.pitch = 0.01;  // phi = 0.01 too
  control::EventLog log;
  control::ControllerMemoryValues rider, alone;
  alone.riderless = true;
  makeLaw(s).sample(in, rider, log);
  makeLaw(s).sample(in, alone, log);
  EXPECT_NEAR(rider.totalTorque, 7132 * 0.01, 1e-9);
  EXPECT_NEAR(alone.totalTorque, 670 * 0.01, 1e-9);
}

// Guards the measured speed that ends braking (z[3]·R_e, the wheels' mean speed plus the pitch rate):
// a vehicle still rolling at 0.06 m/s after the profile's end keeps braking; at 0.04 m/s it stops,
// logs it once and holds the position reference.
TEST(BalanceLaw, BrakingStopsOnlyBelowTheStopSpeedThenHolds) {
  const control::BalanceLaw law = makeLaw();
  control::ControllerMemoryValues m;
  m.mode = control::ControllerMode::Braking;
  m.brakingStartTime = 1.0;
  m.brakingStartSpeed = 0.2;  // 0.2 m/s at 1 m/s², all of it eased (0.4 s < the 3 s release)
  m.speedReference = 0.2;
  control::EventLog log;
  const auto rolling = [](double t, double speed) {
    control::SensorReadings in = still(t);
    in.wheelSpeed = {speed / kRollingRadius, speed / kRollingRadius};
    return in;
  };
  for (int j = 1; j <= 500; ++j) law.sample(rolling(1.0 + j * 1e-3, 0.06), m, log);  // past the 0.4 s
  EXPECT_EQ(m.mode, control::ControllerMode::Braking);
  EXPECT_NEAR(m.speedReference, 0, 1e-12);
  EXPECT_TRUE(log.events().empty());
  const double held = m.positionReference;
  EXPECT_NEAR(held, 0.2 * 0.4 / 3, 1e-5);  // the eased profile covers v0·T/3 (T = 2·v0/a = 0.4 s)
  law.sample(rolling(1.501, 0.04), m, log);
  EXPECT_EQ(m.mode, control::ControllerMode::Stopped);
  EXPECT_DOUBLE_EQ(m.stopTime, 1.501);
  ASSERT_EQ(log.events().size(), 1u);
  EXPECT_EQ(log.events()[0].kind, RunEventKind::Stopped);
  law.sample(rolling(1.502, 0.0), m, log);
  EXPECT_DOUBLE_EQ(m.positionReference, held);
  EXPECT_EQ(log.events().size(), 1u);
}

// Guards the controlled shutdown's end and the Shutdown mode: stopped for the hold time (2 s) after
// a braking with a deadline, the motors are switched off (logged) and get no torque, whatever the pose.
TEST(BalanceLaw, AControlledStopPowersOffAfterItsHoldAndThenCommandsNothing) {
  const control::BalanceLaw law = makeLaw();
  control::ControllerMemoryValues m;
  m.mode = control::ControllerMode::Stopped;
  m.brakingDeadline = 1.5;
  m.stopTime = 3.0;
  control::SensorReadings in = still(4.9);
  in.pitch = -0.3;
  in.pitchRate = 0.2;
  control::EventLog log;
  const control::MotorCommands holding = law.sample(in, m, log);
  EXPECT_EQ(m.mode, control::ControllerMode::Stopped);
  EXPECT_NE(leftTorque(holding), 0.0);
  in.time = 5.0;
  const control::MotorCommands off = law.sample(in, m, log);
  EXPECT_EQ(m.mode, control::ControllerMode::Shutdown);
  ASSERT_EQ(log.events().size(), 1u);
  EXPECT_EQ(log.events()[0].kind, RunEventKind::PoweredOff);
  EXPECT_DOUBLE_EQ(log.events()[0].value, 2.0);
  EXPECT_EQ(leftTorque(off), 0.0);
  EXPECT_EQ(rightTorque(off), 0.0);
  EXPECT_EQ(m.totalTorque, 0.0);
}

}  // namespace
}  // namespace ridersim

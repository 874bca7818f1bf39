// GradeMonitor on the vehicle alone on a ground whose grade is +6 % up to x = 5 m and -4 % from
// x = 6 m (linear between), moved and driven by hand: each sample goes to the class of the grade in
// the direction of travel, with the wheel torque (applied shaft torque · N) and the motors' power
// (applied torque · shaft speed) worked out from the commands and speeds the test sets.

#include <gtest/gtest.h>

#include "ground/ground_profile.h"
#include "sim/grade_monitor.h"
#include "../support/vehicle_alone.h"

namespace ridersim {
namespace {

using test::moveTo;
using test::sampleAt;

std::shared_ptr<const ground::GroundProfile> upThenDown() {
  ground::GroundSpec g;
  g.grade = {{5.0, 0.06}, {6.0, -0.04}};
  return std::make_shared<const ground::GroundProfile>(g);
}

// Guards the classification by the grade in the direction of travel: the same uphill stretch is
// downhill for a vehicle rolling backwards, and a grade below 0.5 % is level.
TEST(GradeMonitor, ClassesEachSampleByTheGradeInTheDirectionOfTravel) {
  const auto rig = test::vehicleAlone(upThenDown());
  const sim::GradeMonitor monitor(*rig, 0.01);
  const sim::GradeRecord& record = monitor.record();

  SimTK::State forward = rig->restingState(1.0);
  moveTo(*rig, forward, 1.0);  // +6 %, rolling forward: uphill
  sampleAt(monitor, forward, 0.01);
  moveTo(*rig, forward, 5.52);  // 6 % - 10 %·0.52 = 0.8 %: still (barely) uphill
  sampleAt(monitor, forward, 0.02);
  moveTo(*rig, forward, 5.58);  // 0.2 %: level
  sampleAt(monitor, forward, 0.03);
  moveTo(*rig, forward, 8.0);   // -4 %: downhill
  sampleAt(monitor, forward, 0.04);
  SimTK::State backward = rig->restingState(-1.0);
  moveTo(*rig, backward, 1.0);  // +6 % under a vehicle rolling back: downhill for it
  sampleAt(monitor, backward, 0.05);

  const sim::GradeStretch& up = record.of(sim::GradeClass::Uphill);
  const sim::GradeStretch& down = record.of(sim::GradeClass::Downhill);
  EXPECT_EQ(up.samples, 2);
  EXPECT_EQ(record.of(sim::GradeClass::Level).samples, 1);
  EXPECT_EQ(down.samples, 2);
  EXPECT_NEAR(up.steepestGrade, 0.06, 1e-12);
  EXPECT_NEAR(up.gradeSum, 0.06 + 0.008, 1e-12);
  EXPECT_NEAR(down.steepestGrade, -0.06, 1e-12);  // the backward sample's
  EXPECT_NEAR(down.gradeSum, -0.04 - 0.06, 1e-12);
  EXPECT_DOUBLE_EQ(record.period, 0.01);
}

// Guards the torque and power bookkeeping: driving uphill at 1 m/s with 2 N·m on the left motor and
// -1 N·m (braking) on the right, each motor's power is its torque times its shaft speed, the wheel
// torque is N times the shaft torque, and a torque above the peak counts a saturated sample.
TEST(GradeMonitor, KeepsTheWheelTorquesAndTheMotorsPowerOfItsClass) {
  const auto rig = test::vehicleAlone(upThenDown());
  const vehicle::VehicleModel& v = rig->vehicle();
  const sim::GradeMonitor monitor(*rig, 0.01);
  const sim::GradeRecord& record = monitor.record();
  SimTK::State s = rig->restingState(1.0);
  moveTo(*rig, s, 1.0);
  v.motors().setCommand(s, Side::Left, 2.0);
  v.motors().setCommand(s, Side::Right, -1.0);
  sampleAt(monitor, s, 0.01);
  const double N = v.gearRatio();
  const double shaftLeft = v.motors().shaftSpeed(s, Side::Left), shaftRight = v.motors().shaftSpeed(s, Side::Right);
  ASSERT_GT(shaftLeft, 0);  // rolling forward: the rotors turn forward relative to the chassis
  const sim::GradeStretch& up = record.of(sim::GradeClass::Uphill);
  EXPECT_NEAR(up.peakAbsTorque[sideIndex(Side::Left)], 2.0 * N, 1e-12);
  EXPECT_NEAR(up.torqueSum[sideIndex(Side::Right)], -1.0 * N, 1e-12);
  EXPECT_NEAR(up.powerSum, 2.0 * shaftLeft - 1.0 * shaftRight, 1e-9);
  EXPECT_NEAR(up.peakDrivingPower, 2.0 * shaftLeft, 1e-9);
  EXPECT_NEAR(up.peakBrakingPower, -1.0 * shaftRight, 1e-9);
  EXPECT_EQ(up.saturatedSamples, 0);

  v.motors().setCommand(s, Side::Left, 10 * v.spec().motor.peakTorque);
  sampleAt(monitor, s, 0.02);
  EXPECT_EQ(up.saturatedSamples, 1);
  EXPECT_NEAR(up.peakAbsTorque[sideIndex(Side::Left)], v.spec().motor.peakTorque * N, 1e-9);
}

}  // namespace
}  // namespace ridersim

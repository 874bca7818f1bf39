// Joint trajectories: exact derivatives, C2 continuity where segments meet, and the shapes' key values.

#include <gtest/gtest.h>

#include <cmath>

#include "core/units.h"
#include "motion/joint_trajectory.h"

namespace ridersim {
namespace {


/// A trajectory that uses every segment type once.
motion::JointTrajectory everySegment() {
  motion::JointTrajectory t(0.0);
  t.append(motion::makeHold(t.endAngle(), 1.0));
  t.append(motion::makeSmoothStep(t.endAngle(), 30 * units::kDegree, 0.5));
  t.append(motion::makeRamp(t.endAngle(), 10 * units::kDegree, 2.0, 0.3));
  t.append(motion::makeSine(t.endAngle(), 12 * units::kDegree, 1.5, 0.4, 6.0, 1.0));
  t.append(motion::makeTable({0, 0.5, 1.2, 2.0}, {10 * units::kDegree, 20 * units::kDegree, 5 * units::kDegree, 15 * units::kDegree}));
  t.append(motion::makeHold(t.endAngle(), 1.0));
  return t;
}

// Central differences of angle and velocity agree with the analytic velocity and acceleration.
TEST(JointTrajectory, DerivativesMatchFiniteDifferences) {
  const motion::JointTrajectory t = everySegment();
  const double h = 1e-6;
  for (double time = 0.013; time < t.endTime(); time += 0.0517) {
    const motion::JointSample s = t.sample(time);
    const double dq = (t.sample(time + h).angle - t.sample(time - h).angle) / (2 * h);
    const double dv = (t.sample(time + h).velocity - t.sample(time - h).velocity) / (2 * h);
    EXPECT_NEAR(s.velocity, dq, 1e-6) << "t = " << time;
    EXPECT_NEAR(s.acceleration, dv, 2e-5) << "t = " << time;
  }
}

// Angle, velocity and acceleration are continuous where one segment hands over to the next.
TEST(JointTrajectory, IsTwiceContinuouslyDifferentiableAtJoins) {
  const motion::JointTrajectory t = everySegment();
  const double joins[] = {1.0, 1.5, 3.5, 9.5, 11.5};
  const double e = 1e-9;
  for (double j : joins) {
    const motion::JointSample a = t.sample(j - e), b = t.sample(j + e);
    EXPECT_NEAR(a.angle, b.angle, 1e-8) << j;
    EXPECT_NEAR(a.velocity, b.velocity, 1e-6) << j;
    if (j != 9.5 && j != 11.5) {  // a table's ends are only C1
      EXPECT_NEAR(a.acceleration, b.acceleration, 1e-5) << j;
    }
  }
}

TEST(JointTrajectory, SmoothStepReachesItsTargetAtRestWithPeakSpeedAtMidpoint) {
  motion::JointTrajectory t(5 * units::kDegree);
  t.append(motion::makeSmoothStep(5 * units::kDegree, 35 * units::kDegree, 0.4));
  EXPECT_NEAR(t.sample(0.4).angle, 35 * units::kDegree, 1e-12);
  EXPECT_NEAR(t.sample(0.2).angle, 20 * units::kDegree, 1e-12);
  // Minimum-jerk peak speed 1.875·Δ/T at the midpoint.
  EXPECT_NEAR(t.sample(0.2).velocity, 1.875 * 30 * units::kDegree / 0.4, 1e-12);
  EXPECT_NEAR(t.sample(0.4 - 1e-12).velocity, 0, 1e-9);
}

TEST(JointTrajectory, RampCruisesAtTheSpeedThatCoversTheDistance) {
  motion::JointTrajectory t(0.0);
  t.append(motion::makeRamp(0.0, 1.0, 2.0, 0.5));  // cruise speed 1/(2 − 0.5)
  EXPECT_NEAR(t.sample(1.0).velocity, 1.0 / 1.5, 1e-12);
  EXPECT_NEAR(t.sample(1.0).acceleration, 0, 1e-12);
  EXPECT_NEAR(t.sample(2.0).angle, 1.0, 1e-12);
  EXPECT_NEAR(t.sample(1.0).angle, 0.5, 1e-12);  // symmetric
}

TEST(JointTrajectory, SineHasItsAmplitudeAndReturnsToItsStart) {
  motion::JointTrajectory t(0.1);
  t.append(motion::makeSine(0.1, 0.2, 2.0, 0.0, 8.0, 1.0));
  // Past the fade the envelope is 1: quarter period after 2 s gives the peak.
  EXPECT_NEAR(t.sample(2.5).angle, 0.1 + 0.2, 1e-12);
  EXPECT_NEAR(t.sample(3.5).angle, 0.1 - 0.2, 1e-12);
  EXPECT_NEAR(t.endAngle(), 0.1, 1e-12);
  EXPECT_NEAR(t.sample(8.0 - 1e-9).velocity, 0, 1e-6);
}

TEST(JointTrajectory, TablePassesThroughItsPointsWithZeroEndSlopes) {
  motion::JointTrajectory t(1.0);
  t.append(motion::makeTable({0, 1, 3, 4}, {1.0, 2.0, -1.0, 0.5}));
  EXPECT_NEAR(t.sample(1.0).angle, 2.0, 1e-12);
  EXPECT_NEAR(t.sample(3.0).angle, -1.0, 1e-12);
  EXPECT_NEAR(t.sample(4.0).angle, 0.5, 1e-12);
  EXPECT_NEAR(t.sample(1e-9).velocity, 0, 1e-6);
  EXPECT_NEAR(t.sample(4 - 1e-9).velocity, 0, 1e-6);
}

TEST(JointTrajectory, HoldsBeforeAndAfterItsSegments) {
  motion::JointTrajectory t(0.0);
  t.append(motion::makeHold(0.0, 1.0));
  t.append(motion::makeSmoothStep(0.0, 0.5, 1.0));
  EXPECT_EQ(t.sample(-3).angle, 0.0);
  EXPECT_EQ(t.sample(100).angle, 0.5);
  EXPECT_EQ(t.sample(100).velocity, 0.0);
  EXPECT_FALSE(t.isConstant());
  motion::JointTrajectory still(0.0);
  still.append(motion::makeHold(0.0, 3.0));
  EXPECT_TRUE(still.isConstant());
}

}  // namespace
}  // namespace ridersim

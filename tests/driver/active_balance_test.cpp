// The driver's postural feedback (driver/active_balance.h): its delay line, and the head-neck
// mode's damping with and without the reflexes, measured on a free decay with the stand fixed.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "driver/active_balance.h"
#include "core/diagnostics.h"
#include "core/paths.h"
#include "driver/delay_line.h"
#include "driver_stand.h"

namespace ridersim::driver {
namespace {

using test::Stand;

TEST(DelayLine, ReturnsTheSampleOfOneDelayAgo) {
  DelayLine<int> line(5, -1);
  line.fill(-7);  // the reading before the start
  EXPECT_EQ(line.lagged(5), -7);
  for (int k = 1; k <= 12; ++k) {
    line.push(k);
    for (int lag = 0; lag <= 5; ++lag) EXPECT_EQ(line.lagged(lag), k - lag >= 1 ? k - lag : -7) << k << " " << lag;
  }
}

TEST(DelayLine, LagOfADelayIsRoundedToSamplesAndAtLeastOne) {
  EXPECT_EQ(PosturalFeedback::lagFor(0.025, 1e-3), 25);
  EXPECT_EQ(PosturalFeedback::lagFor(0.150, 1e-3), 150);
  EXPECT_EQ(PosturalFeedback::lagFor(0.0, 1e-3), 1);
  EXPECT_EQ(PosturalFeedback::lagFor(0.0304, 2e-3), 15);
}

/// The shipped joints file's feedback, read for the reference adult and for a heavier, taller one.
TEST(ActiveBalanceSpec, ScalesToTheSubjectAsThePassiveJointsDo) {
  const PassiveJointParameters file = loadPassiveJoints(dataPath("bodies/driver-joints.yaml"));
  ASSERT_TRUE(file.active);
  const PassiveJointParameters big = file.forSubject(140, 1.9);
  const double stiffness = (140 * 1.9) / (70 * 1.75), damping = 2 * std::pow(1.9 / 1.75, 1.5);
  EXPECT_NEAR(big.active->torso.orientationGain[2], stiffness * file.active->torso.orientationGain[2], 1e-9);
  EXPECT_NEAR(big.active->head.rateGain[0], damping * file.active->head.rateGain[0], 1e-9);
  EXPECT_EQ(big.active->com.positionGain, file.active->com.positionGain);  // per body weight already
  EXPECT_EQ(big.active->neck.delay, file.active->neck.delay);
  // The passive scales leave the feedback alone: it is what the person does about what it has.
  const PassiveJointParameters soft = file.scaled(0.5, 0.5);
  EXPECT_EQ(soft.active->torso.rateGain[2], file.active->torso.rateGain[2]);
}

TEST(ActiveBalanceSpec, AMissingDelayIsRefusedAtItsKey) {
  std::string text;
  for (const char* joint : {"ankle", "lumbar", "neck", "head", "shoulder", "wrist"})
    text += std::string(joint) + ": {stiffness_Nm_per_rad: [1, 1, 1], damping_Nms_per_rad: [1, 1, 1]}\n";
  text += "postural_control: {hand_load_time_constant_s: 1}\n"
          "active_balance:\n"
          "  activation_time_constant_ms: 30\n"
          "  torso: {orientation_gain_Nm_per_rad: [1, 1, 1], rate_gain_Nms_per_rad: [1, 1, 1], delay_ms: 50}\n"
          "  neck: {orientation_gain_Nm_per_rad: [1, 1, 1], rate_gain_Nms_per_rad: [1, 1, 1]}\n"
          "  head: {orientation_gain_Nm_per_rad: [1, 1, 1], rate_gain_Nms_per_rad: [1, 1, 1], delay_ms: 25}\n"
          "  com: {position_gain: 1, velocity_gain_s: 0.3, delay_ms: 150}\n";
  try {
    parsePassiveJoints(text, "joints.yaml");
    FAIL() << "a feedback without its delay was accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].key, "active_balance.neck.delay_ms");
  }
}

/// The head's pitch in space [rad] after a nod: its initial pitch rate relative to the neck, the
/// stand fixed, the actuated joints held, sampled every millisecond for `duration`.
std::vector<double> headNod(bool active, double dampingScale, double duration) {
  anthropometry::SegmentSet set = test::winter175();
  Stand stand(set, false, active, dampingScale);
  stand.holdActuatedJoints();
  if (active)
    stand.system.addEventHandler(new PosturalFeedback(*stand.driver, *stand.driver->activeBalance(), test::kGravity, 1e-3));
  SimTK::State& s = stand.initialise();
  stand.driver->prepareStanding(s, SimTK::Vec3(0, -0.03 * set.totalMass() * test::kGravity, 0));
  stand.system.prescribe(s);
  const SimTK::MobilizedBody& head = stand.matter.getMobilizedBody(stand.driver->body(SegmentKind::Head));
  const SimTK::Rotation R0 = head.getBodyRotation(s);
  head.setUToFitAngularVelocity(s, SimTK::Vec3(0, 0, 0.5));  // 0.5 rad/s nose-up, about the joint's z
  stand.system.project(s, 1e-12);
  SimTK::RungeKuttaMersonIntegrator integrator(stand.system);
  integrator.setAccuracy(1e-6);
  SimTK::TimeStepper stepper(stand.system, integrator);
  stepper.initialize(s);
  std::vector<double> pitch;
  for (double t = 1e-3; t <= duration; t += 1e-3) {
    stepper.stepTo(t);
    const SimTK::State& now = integrator.getState();
    const SimTK::Vec4 aa = (head.getBodyRotation(now) * ~R0).convertRotationToAngleAxis();
    pitch.push_back(aa[0] * aa[3]);
  }
  return pitch;
}

/// Damping ratio from the first two swings about the final value: the half-cycle decrement of a
/// second-order mode, delta = ln|x1/x2|, zeta = delta / sqrt(pi^2 + delta^2).
double dampingRatio(const std::vector<double>& x) {
  const std::size_t n = x.size();
  double rest = 0;
  for (std::size_t k = n - n / 4; k < n; ++k) rest += x[k] / (n / 4);
  std::vector<double> extremes;
  for (std::size_t k = 1; k + 1 < n && extremes.size() < 2; ++k) {
    const double a = x[k - 1] - rest, b = x[k] - rest, c = x[k + 1] - rest;
    if ((b > a && b >= c && b > 0) || (b < a && b <= c && b < 0)) {
      if (!extremes.empty() && (extremes.back() > 0) == (b > 0)) continue;  // a ripple, not a swing
      extremes.push_back(b);
    }
  }
  if (extremes.size() < 2) return 1.0;  // no overshoot: at least critically damped
  const double delta = std::log(std::abs(extremes[0] / extremes[1]));
  return delta / std::sqrt(SimTK::Pi * SimTK::Pi + delta * delta);
}

TEST(PosturalFeedback, ReflexesDampTheHeadNeckModeToAtLeastZeta04) {
  // Passive damping x0.5, x1, x2: the reflexes must keep the mode damped whatever the passive value.
  for (double damping : {0.5, 1.0, 2.0}) {
    const double passive = dampingRatio(headNod(false, damping, 2.0));
    const std::vector<double> nod = headNod(true, damping, 6.0);
    const double active = dampingRatio(nod);
    // No slow growth at a higher frequency either (a delayed rate feedback stronger than the
    // passive damping pumps the light neck near 1/(2 delay)): the last second is still.
    const double rest = nod.back();
    double first = 0, last = 0;
    for (std::size_t k = 0; k < 1000; ++k) first = std::max(first, std::abs(nod[k] - rest));
    for (std::size_t k = nod.size() - 1000; k < nod.size(); ++k) last = std::max(last, std::abs(nod[k] - rest));
    EXPECT_LT(last, 0.01 * first) << damping;
    std::printf("head-neck damping ratio, passive damping x%.1f: passive rider %.3f, active %.3f\n", damping,
                passive, active);
    EXPECT_GE(active, 0.4) << damping;
    EXPECT_GT(active, passive + 0.1) << damping;  // the reflexes are what makes the difference
  }
}

}  // namespace
}  // namespace ridersim::driver

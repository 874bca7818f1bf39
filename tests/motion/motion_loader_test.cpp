// motions/ files: the shipped ones load and move as described; broken ones are rejected by key.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/diagnostics.h"
#include "core/paths.h"
#include "core/units.h"
#include "motion/motion_loader.h"

namespace ridersim {
namespace {


std::vector<std::string> errorKeys(const std::string& text) {
  std::vector<std::string> keys;
  try {
    motion::parseMotionProfile(text, "m.yaml");
  } catch (const InputError& e) {
    for (const Diagnostic& d : e.diagnostics()) keys.push_back(d.key);
  }
  return keys;
}

TEST(MotionLoader, EveryShippedMotionLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dataPath("motions"))) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(motion::loadMotionProfile(entry.path().string())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 6);
}

TEST(MotionLoader, StillHoldsTheReferencePosture) {
  const motion::MotionProfile still = motion::loadMotionProfile(dataPath("motions/still.yaml"));
  EXPECT_TRUE(still.isStill());
  EXPECT_EQ(still.name, "still");
  EXPECT_FALSE(motion::loadMotionProfile(dataPath("motions/knee-bend.yaml")).isStill());
}

TEST(MotionLoader, PanicCrouchStartsAtTwelveSecondsOnBothSides) {
  const motion::MotionProfile p = motion::loadMotionProfile(dataPath("motions/panic-crouch.yaml"));
  for (Side s : kBothSides) {
    const motion::JointTrajectory& knee = p.trajectory(motion::ActuatedJoint::Knee, s);
    EXPECT_EQ(knee.sample(11.99).angle, 0.0);
    EXPECT_GT(knee.sample(12.1).velocity, 0.0);
    EXPECT_NEAR(knee.sample(13).angle, 25 * units::kDegree, 1e-12);
  }
}

// Scenario D's motion: a forward lean, back in the reference posture well before t = 12 s, then
// exactly panic-crouch.yaml's crouch.
TEST(MotionLoader, LeanCruisePanicCrouchEndsInThePanicCrouchFromTheReferencePosture) {
  const motion::MotionProfile d = motion::loadMotionProfile(dataPath("motions/lean-cruise-panic-crouch.yaml"));
  const motion::MotionProfile crouch = motion::loadMotionProfile(dataPath("motions/panic-crouch.yaml"));
  for (Side s : kBothSides) {
    EXPECT_GT(d.trajectory(motion::ActuatedJoint::Hip, s).sample(5).angle, 5 * units::kDegree);  // leaning forward
    for (motion::ActuatedJoint j : motion::kActuatedJoints)
      for (double t = 10.0; t <= 13.0; t += 0.01) {
        EXPECT_NEAR(d.trajectory(j, s).sample(t).angle, crouch.trajectory(j, s).sample(t).angle, 1e-12) << t;
        EXPECT_NEAR(d.trajectory(j, s).sample(t).velocity, crouch.trajectory(j, s).sample(t).velocity, 1e-12) << t;
      }
  }
}

TEST(MotionLoader, PerSideTrajectoriesAreKeptApart) {
  const motion::MotionProfile p = motion::parseMotionProfile(
      "joints:\n  knee_left:\n    - smooth_step: {duration_s: 1, to_deg: 10}\n", "m.yaml");
  EXPECT_NEAR(p.trajectory(motion::ActuatedJoint::Knee, Side::Left).endAngle(), 10 * units::kDegree, 1e-12);
  EXPECT_EQ(p.trajectory(motion::ActuatedJoint::Knee, Side::Right).endAngle(), 0.0);
}

TEST(MotionLoader, BrokenFilesNameTheKey) {
  struct Case { const char* text; const char* key; };
  const Case cases[] = {
      {"joints:\n  kne:\n    - hold: {duration_s: 1}\n", "joints.kne"},
      {"joints:\n  knee:\n    - wiggle: {duration_s: 1}\n", "joints.knee[0].wiggle"},
      {"joints:\n  knee:\n    - hold: {duration_s: -1}\n", "joints.knee[0].hold.duration_s"},
      {"joints:\n  knee:\n    - hold: {}\n", "joints.knee[0].hold.duration_s"},
      {"joints:\n  knee:\n    - table: {time_s: [0, 2, 1], angle_deg: [0, 1, 2]}\n", "joints.knee[0].table.time_s"},
      {"joints:\n  knee:\n    - table: {time_s: [0, 1, 2], angle_deg: [0, .nan, 2]}\n", "joints.knee[0].table.angle_deg[1]"},
      {"joints:\n  knee:\n    - table: {time_s: [0, 1], angle_deg: [5, 2]}\n", "joints.knee[0].table.angle_deg"},
      {"joints:\n  knee:\n    - table: {time_s: [0, 1], angle_deg: [0]}\n", "joints.knee[0].table"},
      {"joints:\n  knee:\n    - ramp: {duration_s: 1, to_deg: 3, blend_s: 0.8}\n", "joints.knee[0].ramp.blend_s"},
      {"joints:\n  knee:\n    - smooth_step: {duration_s: 1, to_deg: 400}\n", "joints.knee[0].smooth_step.to_deg"},
      {"joints:\n  knee: [ {hold: {duration_s: 1}} ]\n  knee_left: [ {hold: {duration_s: 1}} ]\n", "joints.knee_left"},
      {"joints:\n  knee: 3\n", "joints.knee"},
      {"joint:\n  knee: []\n", "joint"},
  };
  for (const Case& c : cases) {
    const auto keys = errorKeys(c.text);
    ASSERT_FALSE(keys.empty()) << c.text;
    EXPECT_EQ(keys.front(), c.key) << c.text;
  }
}

TEST(MotionLoader, UnknownJointSuggestsTheClosest) {
  try {
    motion::parseMotionProfile("joints:\n  elbw: []\n", "m.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'elbow'"), std::string::npos) << e.what();
  }
}

TEST(MotionLoader, MissingFileIsAnInputError) {
  EXPECT_THROW(motion::loadMotionProfile("no/such/motion.yaml"), InputError);
}

}  // namespace
}  // namespace ridersim

// OpenSim .mot/.sto tables: read as OpenSim writes them, refused with the file, line and column when
// broken, and turned into prescribed joint trajectories through the default coordinate map.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "core/units.h"
#include "motion/lowpass_filter.h"
#include "motion/opensim_table.h"
#include "motion/table_motion.h"

namespace ridersim {
namespace {

using motion::ActuatedJoint;

constexpr double kDeg = units::kDegree;

/// A minimum-jerk rise of `amplitude` from `start` over [t0, t0 + d].
double minimumJerk(double t, double t0, double d, double amplitude) {
  const double s = std::clamp((t - t0) / d, 0.0, 1.0);
  return amplitude * s * s * s * (10 - 15 * s + 6 * s * s);
}

/// A table as OpenSim's Inverse Kinematics writes it (Rajagopal 2016's coordinates, header and all): a
/// crouch of the hips and knees by 20° and the elbows by 10° from 0.2 s over 0.5 s, sampled at 100 Hz.
std::string ikTable(int rows = 101, const std::string& nRows = "", bool inDegrees = true) {
  std::ostringstream out;
  out << "Coordinates\nversion=1\nnRows=" << (nRows.empty() ? std::to_string(rows) : nRows)
      << "\nnColumns=12\ninDegrees=" << (inDegrees ? "yes" : "no")
      << "\n\nUnits are S.I. units (second, meters, Newtons, ...)\n"
         "If the header above contains a line with 'inDegrees', this indicates whether rotational values are in "
         "degrees (yes) or radians (no).\n\nendheader\n"
         "time\tpelvis_tilt\tpelvis_ty\thip_flexion_r\tknee_angle_r\tankle_angle_r\thip_flexion_l\tknee_angle_l"
         "\tankle_angle_l\tlumbar_extension\telbow_flex_r\telbow_flex_l\n";
  const double unit = inDegrees ? 1.0 : kDeg;
  for (int i = 0; i < rows; ++i) {
    const double t = 0.01 * i;
    const double legs = minimumJerk(t, 0.2, 0.5, 20), arms = minimumJerk(t, 0.2, 0.5, 10);
    out << fmt::format("{:.8f}\t{:.8f}\t0.93\t{:.8f}\t{:.8f}\t{:.8f}\t{:.8f}\t{:.8f}\t{:.8f}\t-5\t{:.8f}\t{:.8f}\n", t,
                       -2 * unit, (8 + legs) * unit, (12 + legs) * unit, (5 + 0.5 * legs) * unit, (8 + legs) * unit,
                       (12 + legs) * unit, (5 + 0.5 * legs) * unit, (80 + arms) * unit, (80 + arms) * unit);
  }
  return out.str();
}

/// The first diagnostic of reading `text` as a table and then as a motion (empty if both succeed).
Diagnostic firstProblem(const std::string& text, const motion::MotionTableSettings& settings = {}) {
  try {
    motion::motionFromTable(motion::parseOpenSimTable(text, "ik.mot"), settings);
  } catch (const InputError& e) {
    return e.diagnostics().front();
  }
  return {};
}

TEST(OpenSimTable, ReadsTheHeaderAndColumnsOfAnInverseKinematicsResult) {
  const motion::OpenSimTable t = motion::parseOpenSimTable(ikTable(), "ik.mot");
  EXPECT_EQ(t.name, "Coordinates");
  EXPECT_TRUE(t.inDegrees);
  EXPECT_EQ(t.labels.size(), 11u);
  EXPECT_EQ(t.labelLine, 11);
  ASSERT_EQ(t.times.size(), 101u);
  EXPECT_DOUBLE_EQ(t.times.back(), 1.0);
  EXPECT_EQ(t.rowLines.front(), 12);
  const int knee = t.find("knee_angle_r");
  ASSERT_GE(knee, 0);
  EXPECT_NEAR(t.values[knee].back(), 32, 1e-9);
}

TEST(OpenSimTable, ReadsOpenSim4StatePathsAsCoordinateNames) {
  const std::string text =
      "states\nversion=1\nnRows=2\nnColumns=3\ninDegrees=no\nendheader\n"
      "time /jointset/knee_r/knee_angle_r/value /jointset/knee_r/knee_angle_r/speed\n0 0.1 0\n0.01 0.2 10\n";
  const motion::OpenSimTable t = motion::parseOpenSimTable(text, "states.sto");
  EXPECT_FALSE(t.inDegrees);
  EXPECT_EQ(t.find("knee_angle_r"), 0);
  EXPECT_EQ(t.find("/jointset/knee_r/knee_angle_r/speed"), 1);
  EXPECT_EQ(t.valueColumns[0][1], 6);  // spaces as separators, columns counted in characters
}

TEST(OpenSimTable, RefusesBrokenTablesNamingLineAndColumn) {
  const std::string head = "m\nversion=1\nnRows=3\nnColumns=2\ninDegrees=yes\nendheader\ntime\tknee_angle_r\n";
  const auto problem = [](const std::string& text) {
    try {
      motion::parseOpenSimTable(text, "m.mot");
    } catch (const InputError& e) {
      return e.diagnostics().front();
    }
    return Diagnostic{};
  };
  Diagnostic d = problem(head + "0\t1\n0.02\t2\n0.01\t3\n");  // time decreases on line 10
  EXPECT_EQ(d.file, "m.mot");
  EXPECT_EQ(d.line, 10);
  EXPECT_EQ(d.column, 1);
  EXPECT_NE(d.message.find("times must increase"), std::string::npos) << d.message;
  d = problem(head + "0\t1\n0.01\t2\n");  // nRows=3 on line 3, two rows
  EXPECT_EQ(d.line, 3);
  EXPECT_NE(d.message.find("nRows=3 but the table has 2 rows"), std::string::npos) << d.message;
  d = problem(head + "0\t1\n0.01\tx2\n0.02\t3\n");
  EXPECT_EQ(d.line, 9);
  EXPECT_EQ(d.column, 6);
  EXPECT_NE(d.message.find("'x2' in column 'knee_angle_r'"), std::string::npos) << d.message;
  d = problem(head + "0\t1\n0.01\n0.02\t3\n");
  EXPECT_EQ(d.line, 9);
  EXPECT_NE(d.message.find("1 values on this row for 2 columns"), std::string::npos) << d.message;
  d = problem("m\nversion=1\nendheader\ntime\tq\n0\t1\n");
  EXPECT_EQ(d.line, 3);
  EXPECT_NE(d.message.find("inDegrees"), std::string::npos) << d.message;
  d = problem("m\nversion=1\ninDegrees=yes\ntime\tq\n0\t1\n");
  EXPECT_NE(d.message.find("no 'endheader' line"), std::string::npos) << d.message;
  d = problem("m\nversion=1\ninDegrees=yes\nendheader\nt\tq\n0\t1\n");
  EXPECT_EQ(d.line, 5);
  EXPECT_NE(d.message.find("expected 'time' first"), std::string::npos) << d.message;
}

TEST(TableMotion, TheDefaultMapDrivesHipsKneesAndElbowsByTheirChangeFromTheFirstRow) {
  const motion::MotionProfile p = motion::motionFromTable(motion::parseOpenSimTable(ikTable(), "ik.mot"), {});
  for (Side side : kBothSides) {
    for (double t : {0.0, 0.1, 0.33, 0.45, 0.6, 0.95, 2.0}) {
      EXPECT_NEAR(p.trajectory(ActuatedJoint::Knee, side).sample(t).angle, minimumJerk(t, 0.2, 0.5, 20) * kDeg, 1e-4 * kDeg)
          << t;
      EXPECT_NEAR(p.trajectory(ActuatedJoint::Hip, side).sample(t).angle, minimumJerk(t, 0.2, 0.5, 20) * kDeg, 1e-4 * kDeg);
      EXPECT_NEAR(p.trajectory(ActuatedJoint::Elbow, side).sample(t).angle, minimumJerk(t, 0.2, 0.5, 10) * kDeg, 1e-4 * kDeg);
    }
    // The acceleration the prescribed motion needs: the minimum-jerk rise's own, 60·A/d² · s(1-3s+2s²), to 2 %.
    const double s = 0.2, expected = 60 * 20 * kDeg / 0.25 * s * (1 - 3 * s + 2 * s * s);
    EXPECT_NEAR(p.trajectory(ActuatedJoint::Knee, side).sample(0.2 + s * 0.5).acceleration, expected, 0.02 * expected);
  }
  EXPECT_TRUE(p.warnings.empty());
  EXPECT_EQ(p.description, "Coordinates");
}

TEST(TableMotion, RadiansAsTheHeaderSays) {
  const motion::MotionProfile p =
      motion::motionFromTable(motion::parseOpenSimTable(ikTable(101, "", false), "ik.mot"), {});
  EXPECT_NEAR(p.trajectory(ActuatedJoint::Knee, Side::Left).sample(1).angle, 20 * kDeg, 1e-9);
}

TEST(TableMotion, SettingsNegateHoldAndDelay) {
  motion::MotionTableSettings s;
  s.columns.kneeLeft = "-knee_angle_l";  // gait2392's convention
  s.columns.elbowRight = "hold";
  s.startTime = 2;
  const motion::MotionProfile p = motion::motionFromTable(motion::parseOpenSimTable(ikTable(), "ik.mot"), s);
  EXPECT_NEAR(p.trajectory(ActuatedJoint::Knee, Side::Left).sample(3).angle, -20 * kDeg, 1e-9);
  EXPECT_NEAR(p.trajectory(ActuatedJoint::Knee, Side::Right).sample(2.45).angle, minimumJerk(0.45, 0.2, 0.5, 20) * kDeg,
              1e-4 * kDeg);
  EXPECT_EQ(p.trajectory(ActuatedJoint::Knee, Side::Right).sample(1.9).angle, 0.0);  // held before start_s
  EXPECT_TRUE(p.trajectory(ActuatedJoint::Elbow, Side::Right).isConstant());
}

TEST(TableMotion, ItsOwnColumnsComeFirst) {
  std::string text = "joint_angles\nversion=1\nnRows=6\nnColumns=3\ninDegrees=yes\nendheader\n"
                     "time\tknee_left_flexion\tknee_angle_l\n";
  for (int i = 0; i < 6; ++i) text += fmt::format("{}\t{}\t{}\n", 0.1 * i, 60 + i, 0);
  motion::MotionTableSettings s;
  for (Side side : kBothSides) {
    s.columns.of(ActuatedJoint::Hip, side) = "hold";
    s.columns.of(ActuatedJoint::Elbow, side) = "hold";
  }
  s.columns.kneeRight = "hold";
  const motion::MotionProfile p = motion::motionFromTable(motion::parseOpenSimTable(text, "run.mot"), s);
  EXPECT_NEAR(p.trajectory(ActuatedJoint::Knee, Side::Left).sample(0.5).angle, 5 * kDeg, 1e-9);
}

TEST(TableMotion, RefusesAMissingColumnNamingIt) {
  std::string text = ikTable();
  text.replace(text.find("\tknee_angle_l"), 13, "\tknee_angle_x");
  Diagnostic d = firstProblem(text);
  EXPECT_EQ(d.file, "ik.mot");
  EXPECT_EQ(d.line, 11);
  EXPECT_NE(d.message.find("no column for the left knee (looked for 'knee_left_flexion' and 'knee_angle_l')"),
            std::string::npos) << d.message;
  motion::MotionTableSettings s;
  s.columns.hipRight = "-hip_flex_r";
  d = firstProblem(ikTable(), s);
  EXPECT_NE(d.message.find("driver.motion_table.columns.hip_right names column 'hip_flex_r'"), std::string::npos)
      << d.message;
}

TEST(TableMotion, RefusesAnglesNoJointReachesAndTooFewRows) {
  // Radians read as degrees is harmless; degrees read as radians moves a knee by 1146°.
  std::string wrong = ikTable();
  wrong.replace(wrong.find("inDegrees=yes"), 13, "inDegrees=no");
  Diagnostic d = firstProblem(wrong);
  EXPECT_NE(d.message.find("beyond ±150°"), std::string::npos) << d.message;
  EXPECT_GT(d.line, 11);
  d = firstProblem(ikTable(5));
  EXPECT_NE(d.message.find("5 rows: a motion needs at least 6"), std::string::npos) << d.message;
}

TEST(TableMotion, WarnsOfARecordingThatStartsMoving) {
  std::string text = "m\nversion=1\ninDegrees=yes\nendheader\ntime\tknee_angle_r\tknee_angle_l\n";
  for (int i = 0; i < 10; ++i) text += fmt::format("{}\t{}\t{}\n", 0.01 * i, 2.0 * i, 2.0 * i);  // 200°/s
  motion::MotionTableSettings s;
  for (Side side : kBothSides) {
    s.columns.of(ActuatedJoint::Hip, side) = "hold";
    s.columns.of(ActuatedJoint::Elbow, side) = "hold";
  }
  const motion::MotionProfile p = motion::motionFromTable(motion::parseOpenSimTable(text, "m.mot"), s);
  ASSERT_EQ(p.warnings.size(), 4u);  // both knees, at both ends
  EXPECT_NE(p.warnings[0].message.find("moves at 200.0°/s at the table's first row"), std::string::npos)
      << p.warnings[0].message;
}

TEST(LowpassFilter, PassesSlowMotionStopsNoiseAndKeepsTheEnds) {
  const double rate = 100;
  std::vector<double> slow, noisy;
  for (int i = 0; i <= 200; ++i) {
    const double t = i / rate;
    slow.push_back(minimumJerk(t, 0.5, 1.0, 1.0));
    noisy.push_back(slow.back() + 0.05 * std::sin(2 * units::kPi * 30 * t));
  }
  const std::vector<double> f = motion::lowpassZeroLag(noisy, rate, 6);
  double worst = 0;
  for (std::size_t i = 0; i < f.size(); ++i) worst = std::max(worst, std::abs(f[i] - slow[i]));
  EXPECT_LT(worst, 0.01);  // 30 Hz noise of 0.05 down below 0.002, the 1 s rise kept to 1 %
  EXPECT_NEAR(f.front(), 0, 2e-3);
  EXPECT_NEAR(f.back(), 1, 2e-3);
  // At the cutoff the pair passes 1/√2 of a sine (Winter's correction), within 3 %.
  std::vector<double> sine;
  for (int i = 0; i <= 2000; ++i) sine.push_back(std::sin(2 * units::kPi * 6 * i / rate));
  const std::vector<double> g = motion::lowpassZeroLag(sine, rate, 6);
  double peak = 0;
  for (std::size_t i = 500; i < 1500; ++i) peak = std::max(peak, std::abs(g[i]));
  EXPECT_NEAR(peak, 1 / std::sqrt(2.0), 0.03);
}

TEST(TableMotion, RefusesACutoffTheSamplingCannotCarry) {
  motion::MotionTableSettings s;
  s.lowpassCutoff = 45;  // rows 0.01 s apart: at most 40.1 Hz
  const Diagnostic d = firstProblem(ikTable(), s);
  EXPECT_EQ(d.key, "driver.motion_table.lowpass_cutoff_hz");
  EXPECT_TRUE(d.file.empty());  // the scenario's setting: located there by the caller
  EXPECT_NE(d.message.find("below 40.1 Hz"), std::string::npos) << d.message;
  s.lowpassCutoff = 6;
  EXPECT_TRUE(firstProblem(ikTable(), s).message.empty());
}

}  // namespace
}  // namespace ridersim

#include "motion/table_motion.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "core/simbody.h"
#include "core/units.h"
#include "motion/lowpass_filter.h"

namespace ridersim::motion {

namespace {

/// Largest change from the table's first row [deg]: beyond it no human elbow, hip or knee goes (as in
/// the YAML motions, motion_loader.cpp).
constexpr double kMaxChangeDeg = 150.0;
/// A quintic spline needs six points.
constexpr std::size_t kMinRows = 6;
/// Speed at a table's end beyond which the start or end of the motion is a jump worth a warning [deg/s].
constexpr double kEndSpeedWarningDegPerS = 2.0;
/// Largest departure of a row's time step from the mean that still counts as evenly sampled.
constexpr double kUniformStepTolerance = 0.01;

/// The coordinate of OpenSim's full-body models for a joint (table_motion.h).
std::string openSimCoordinate(ActuatedJoint joint, Side side) {
  const char* s = side == Side::Left ? "l" : "r";
  switch (joint) {
    case ActuatedJoint::Elbow: return fmt::format("elbow_flex_{}", s);
    case ActuatedJoint::Hip: return fmt::format("hip_flexion_{}", s);
    case ActuatedJoint::Knee: return fmt::format("knee_angle_{}", s);
  }
  return {};
}

/// The column ridersim writes in joint_angles.mot for a joint.
std::string ridersimColumn(ActuatedJoint joint, Side side) {
  return fmt::format("{}_{}_flexion", jointName(joint), sideName(side));
}

/// A quintic spline through a column's samples, on the table's local time. The spline is a quintic
/// polynomial between knots; each piece is rebuilt once from the spline's value, slope and curvature
/// at its two ends (exactly that polynomial), so that sampling it, at every realization of the
/// model, is a search and a Horner sum rather than Simbody's general spline evaluation.
class SplineSegment final : public TrajectorySegment {
 public:
  SplineSegment(const SimTK::Spline& spline, std::vector<double> knots) : knots_(std::move(knots)) {
    const auto at = [&](double x) {
      const SimTK::Vector v(1, x);
      return std::array<double, 3>{spline.calcValue(v), spline.calcDerivative(std::vector<int>{0}, v),
                                   spline.calcDerivative(std::vector<int>{0, 0}, v)};
    };
    std::array<double, 3> left = at(knots_.front());
    for (std::size_t i = 0; i + 1 < knots_.size(); ++i) {
      const std::array<double, 3> right = at(knots_[i + 1]);
      pieces_.push_back(piece(left, right, knots_[i + 1] - knots_[i]));
      left = right;
    }
  }
  double duration() const override { return knots_.back(); }
  JointSample sample(double tau) const override {
    tau = std::clamp(tau, knots_.front(), knots_.back());
    const std::size_t i = std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(knots_.begin(), knots_.end(), tau) - knots_.begin()), pieces_.size()) - 1;
    const double h = knots_[i + 1] - knots_[i], s = (tau - knots_[i]) / h;
    const std::array<double, 6>& c = pieces_[i];
    double p = c[5], dp = 5 * c[5], ddp = 20 * c[5];
    for (int k = 4; k >= 0; --k) {
      p = p * s + c[static_cast<std::size_t>(k)];
      if (k >= 1) dp = dp * s + k * c[static_cast<std::size_t>(k)];
      if (k >= 2) ddp = ddp * s + k * (k - 1) * c[static_cast<std::size_t>(k)];
    }
    return {p, dp / h, ddp / (h * h)};
  }

 private:
  /// The quintic in s = (t - t_i)/h with value, slope and curvature `a` at s = 0 and `b` at s = 1.
  static std::array<double, 6> piece(const std::array<double, 3>& a, const std::array<double, 3>& b, double h) {
    const double c0 = a[0], c1 = h * a[1], c2 = 0.5 * h * h * a[2];
    const double Y = b[0] - (c0 + c1 + c2), V = h * b[1] - (c1 + 2 * c2), A = h * h * b[2] - 2 * c2;
    return {c0, c1, c2, 10 * Y - 4 * V + 0.5 * A, -15 * Y + 7 * V - A, 6 * Y - 3 * V + 0.5 * A};
  }

  std::vector<double> knots_;                 ///< local times of the rows, from 0
  std::vector<std::array<double, 6>> pieces_; ///< one quintic per interval
};

/// Which column drives a joint, and with which sign; column -1: the joint holds the reference.
struct ColumnChoice {
  int column = -1;
  double sign = 1;
};

class TableReader {
 public:
  TableReader(const OpenSimTable& table, const MotionTableSettings& settings, const std::string& key)
      : table_(table), settings_(settings), key_(key) {}

  MotionProfile read() {
    MotionProfile profile;
    profile.sourceFile = table_.file;
    profile.name = std::filesystem::path(table_.file).stem().string();
    profile.description = table_.name.empty() ? "an OpenSim table" : table_.name;
    if (table_.times.size() < kMinRows)
      error(table_.rowLines.empty() ? table_.labelLine : table_.rowLines.back(), 1,
            fmt::format("{} rows: a motion needs at least {} (the quintic spline through them)", table_.times.size(),
                        kMinRows));
    checkSampling();
    diagnostics_.throwIfErrors();
    for (ActuatedJoint joint : kActuatedJoints)
      for (Side side : kBothSides) {
        const ColumnChoice c = choose(joint, side);
        if (c.column >= 0) profile.trajectory(joint, side) = trajectory(joint, side, c, profile.warnings);
      }
    diagnostics_.throwIfErrors();
    return profile;
  }

 private:
  void error(int line, int column, const std::string& message) {
    Diagnostic d;
    d.file = table_.file;
    d.line = line;
    d.column = column;
    d.message = message;
    diagnostics_.error(d);
  }

  std::string columnList() const {
    std::string out;
    for (std::size_t k = 0; k < table_.labels.size() && k < 40; ++k) out += (k ? ", " : "") + table_.labels[k];
    return table_.labels.size() > 40 ? out + ", ..." : out;
  }

  ColumnChoice choose(ActuatedJoint joint, Side side) {
    const std::string setting = settings_.columns.of(joint, side);
    const std::string key = fmt::format("{}.columns.{}_{}", key_, jointName(joint), sideName(side));
    ColumnChoice c;
    if (setting == "hold") return c;
    if (!setting.empty()) {
      const bool negated = setting[0] == '-';
      const std::string name = negated ? setting.substr(1) : setting;
      c.sign = negated ? -1 : 1;
      c.column = table_.find(name);
      if (c.column < 0)
        error(table_.labelLine, 1, fmt::format("{} names column '{}', which this table does not have; its columns: {}",
                                               key, name, columnList()));
      return c;
    }
    c.column = table_.find(ridersimColumn(joint, side));
    if (c.column < 0) c.column = table_.find(openSimCoordinate(joint, side));
    if (c.column < 0)
      error(table_.labelLine, 1,
            fmt::format("no column for the {} {} (looked for '{}' and '{}'): map one with {}, or 'hold'; this table's "
                        "columns: {}", sideName(side), jointName(joint), ridersimColumn(joint, side),
                        openSimCoordinate(joint, side), key, columnList()));
    return c;
  }

  /// The filter needs evenly spaced rows and a cutoff below their Nyquist frequency.
  void checkSampling() {
    if (settings_.lowpassCutoff <= 0 || table_.times.size() < kMinRows) return;
    const std::size_t n = table_.times.size();
    const double step = (table_.times.back() - table_.times.front()) / static_cast<double>(n - 1);
    for (std::size_t i = 1; i < n; ++i) {
      const double dt = table_.times[i] - table_.times[i - 1];
      if (std::abs(dt - step) > kUniformStepTolerance * step) {
        error(table_.rowLines[i], 1,
              fmt::format("rows {:g} s apart here against {:g} s on average: {}.lowpass_cutoff_hz filters evenly "
                          "spaced rows only (resample the table, or set it to 0)", dt, step, key_));
        return;
      }
    }
    if (settings_.lowpassCutoff >= maxLowpassCutoff(1.0 / step)) {
      Diagnostic d;  // the scenario's setting, not the table, is at fault
      d.key = key_ + ".lowpass_cutoff_hz";
      d.message = fmt::format("{:g} Hz is too high for rows {:g} s apart: below {:g} Hz", settings_.lowpassCutoff, step,
                              maxLowpassCutoff(1.0 / step));
      diagnostics_.error(d);
    }
  }

  JointTrajectory trajectory(ActuatedJoint joint, Side side, const ColumnChoice& c, std::vector<Diagnostic>& warnings) {
    const std::vector<double>& v = table_.values[c.column];
    const double toRad = table_.inDegrees ? units::kDegree : 1.0;
    const std::size_t n = v.size();
    std::vector<double> change(n);
    for (std::size_t i = 0; i < n; ++i) {
      change[i] = c.sign * (v[i] - v[0]) * toRad;
      if (std::abs(change[i]) > kMaxChangeDeg * units::kDegree) {
        error(table_.rowLines[i], table_.valueColumns[c.column][i],
              fmt::format("'{}' moves the {} {} {:.1f}° from its first row: beyond ±{:g}°, further than a human joint "
                          "goes (radians in a file that says inDegrees=yes, or the other way round?)",
                          table_.labels[c.column], sideName(side), jointName(joint), change[i] / units::kDegree,
                          kMaxChangeDeg));
        return JointTrajectory(0.0);
      }
    }
    if (settings_.lowpassCutoff > 0) {
      const double rate = static_cast<double>(n - 1) / (table_.times.back() - table_.times.front());
      change = lowpassZeroLag(change, rate, settings_.lowpassCutoff);
    }
    SimTK::Vector x(static_cast<int>(n));
    SimTK::Vector_<SimTK::Real> y(static_cast<int>(n));
    for (std::size_t i = 0; i < n; ++i) {
      x[static_cast<int>(i)] = table_.times[i] - table_.times.front();
      y[static_cast<int>(i)] = change[i];
    }
    std::vector<double> knots(n);
    for (std::size_t i = 0; i < n; ++i) knots[i] = x[static_cast<int>(i)];
    auto segment = std::make_unique<SplineSegment>(
        SimTK::SplineFitter<SimTK::Real>::fitForSmoothingParameter(5, x, y, 0.0).getSpline(), std::move(knots));
    warnAboutEnds(*segment, joint, side, c, warnings);
    JointTrajectory t(0.0);
    if (settings_.startTime > 0) t.append(makeHold(0.0, settings_.startTime));
    t.append(std::move(segment));
    return t;
  }

  /// Before the table and after it the joint holds still: a table that starts or ends moving makes a
  /// jump in speed there.
  void warnAboutEnds(const SplineSegment& s, ActuatedJoint joint, Side side, const ColumnChoice& c,
                     std::vector<Diagnostic>& warnings) const {
    const double ends[2] = {s.sample(0).velocity, s.sample(s.duration()).velocity};
    for (int k = 0; k < 2; ++k) {
      const double speed = std::abs(ends[k]) / units::kDegree;
      if (speed <= kEndSpeedWarningDegPerS) continue;
      Diagnostic d;
      d.severity = Diagnostic::Severity::Warning;
      d.file = table_.file;
      d.line = k == 0 ? table_.rowLines.front() : table_.rowLines.back();
      d.column = table_.valueColumns[c.column].front();
      d.message = fmt::format("the {} {} ('{}') moves at {:.1f}°/s at the table's {} row, and holds still {} it: a jump "
                              "in speed (trim the table to {} at rest)", sideName(side), jointName(joint),
                              table_.labels[c.column], speed, k == 0 ? "first" : "last", k == 0 ? "before" : "after",
                              k == 0 ? "start" : "end");
      warnings.push_back(d);
    }
  }

  const OpenSimTable& table_;
  const MotionTableSettings& settings_;
  std::string key_;
  Diagnostics diagnostics_;
};

}  // namespace

namespace {

/// The setting of one joint, for a const or a mutable Columns.
template <class Columns>
auto& columnOf(Columns& c, ActuatedJoint joint, Side side) {
  const bool left = side == Side::Left;
  switch (joint) {
    case ActuatedJoint::Elbow: return left ? c.elbowLeft : c.elbowRight;
    case ActuatedJoint::Hip: return left ? c.hipLeft : c.hipRight;
    case ActuatedJoint::Knee: break;
  }
  return left ? c.kneeLeft : c.kneeRight;
}

}  // namespace

std::string& MotionTableSettings::Columns::of(ActuatedJoint joint, Side side) { return columnOf(*this, joint, side); }

const std::string& MotionTableSettings::Columns::of(ActuatedJoint joint, Side side) const {
  return columnOf(*this, joint, side);
}

MotionProfile motionFromTable(const OpenSimTable& table, const MotionTableSettings& settings,
                              const std::string& settingsKey) {
  return TableReader(table, settings, settingsKey).read();
}

}  // namespace ridersim::motion

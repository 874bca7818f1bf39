#pragma once
// A prescribed joint-angle trajectory q(t) with continuous angle, velocity and acceleration.
//
// A trajectory is a chain of segments, each starting where the previous one ended: hold, smooth step
// (minimum-jerk), ramp (constant speed with smooth blends), sine (with a smooth fade in and out) and
// table (clamped cubic spline). Every segment except the table starts and ends at rest (zero velocity
// and acceleration), so the chain is C2 wherever segments meet; a table is C2 inside and has zero
// velocity at its ends. Before the first segment and after the last, the angle is held.
// Angles in rad, times in s.

#include <memory>
#include <vector>

namespace ridersim::motion {

/// Angle [rad], angular velocity [rad/s] and acceleration [rad/s²] at one instant.
struct JointSample {
  double angle = 0;
  double velocity = 0;
  double acceleration = 0;
};

/// One piece of a trajectory, on local time tau in [0, duration()].
class TrajectorySegment {
 public:
  virtual ~TrajectorySegment() = default;
  virtual double duration() const = 0;
  virtual JointSample sample(double tau) const = 0;
  /// False for a segment that keeps its angle (a hold).
  virtual bool moves() const { return true; }
};

/// Hold the start angle.
std::unique_ptr<TrajectorySegment> makeHold(double start, double duration);
/// Minimum-jerk move from `start` to `end` (quintic 10s³ − 15s⁴ + 6s⁵).
std::unique_ptr<TrajectorySegment> makeSmoothStep(double start, double end, double duration);
/// Constant-speed move from `start` to `end` whose speed rises and falls over `blend` at each end
/// (smoothstep velocity blends, so the acceleration is continuous). 0 < blend <= duration/2.
std::unique_ptr<TrajectorySegment> makeRamp(double start, double end, double duration, double blend);
/// start + e(tau)·amplitude·sin(2π tau/period + phase) with a minimum-jerk envelope e rising over
/// `fade` at the start and falling over `fade` at the end (so it starts and ends at rest at `start`).
std::unique_ptr<TrajectorySegment> makeSine(double start, double amplitude, double period, double phase,
                                            double duration, double fade);
/// Clamped cubic spline (zero end velocities) through (times[i], angles[i]); times[0] = 0, increasing.
std::unique_ptr<TrajectorySegment> makeTable(std::vector<double> times, std::vector<double> angles);

class JointTrajectory {
 public:
  /// A trajectory that holds `initial` until segments are appended.
  explicit JointTrajectory(double initial = 0.0) : initial_(initial) {}

  /// Appends a segment; it must start at endAngle() (the segment factories take that start).
  void append(std::unique_ptr<TrajectorySegment> segment);

  JointSample sample(double t) const;
  double endAngle() const;
  double endTime() const;
  bool empty() const { return segments_.empty(); }
  /// True if no segment moves the joint.
  bool isConstant() const;

 private:
  double initial_;
  std::vector<std::shared_ptr<const TrajectorySegment>> segments_;  // shared: trajectories are copyable
  std::vector<double> startTimes_;
};

}  // namespace ridersim::motion

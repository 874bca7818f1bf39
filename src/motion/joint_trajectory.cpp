#include "motion/joint_trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ridersim::motion {

namespace {

constexpr double kTwoPi = 6.28318530717958647692;

// Minimum-jerk shape p(s) = 10s³ − 15s⁴ + 6s⁵ on s in [0, 1] and its first two derivatives.
struct Shape {
  double p, dp, ddp;
};
Shape minimumJerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  const double s2 = s * s, s3 = s2 * s;
  return {s3 * (10 - 15 * s + 6 * s2), 30 * s2 * (1 - 2 * s + s2), 60 * s * (1 - 3 * s + 2 * s2)};
}

class Hold final : public TrajectorySegment {
 public:
  Hold(double start, double duration) : start_(start), duration_(duration) {}
  double duration() const override { return duration_; }
  JointSample sample(double) const override { return {start_, 0, 0}; }
  bool moves() const override { return false; }

 private:
  double start_, duration_;
};

class SmoothStep final : public TrajectorySegment {
 public:
  SmoothStep(double start, double end, double duration)
      : start_(start), rise_(end - start), duration_(duration) {}
  double duration() const override { return duration_; }
  JointSample sample(double tau) const override {
    const Shape s = minimumJerk(tau / duration_);
    return {start_ + rise_ * s.p, rise_ * s.dp / duration_, rise_ * s.ddp / (duration_ * duration_)};
  }

 private:
  double start_, rise_, duration_;
};

class Ramp final : public TrajectorySegment {
 public:
  Ramp(double start, double end, double duration, double blend)
      : start_(start), end_(end), duration_(duration), blend_(blend),
        speed_((end - start) / (duration - blend)) {}
  double duration() const override { return duration_; }
  JointSample sample(double tau) const override {
    tau = std::clamp(tau, 0.0, duration_);
    if (tau < blend_) {  // speeding up: v·h(s), h = 3s² − 2s³, position v·b·(s³ − s⁴/2)
      const double s = tau / blend_;
      return {start_ + speed_ * blend_ * (s * s * s - 0.5 * s * s * s * s),
              speed_ * s * s * (3 - 2 * s), speed_ * 6 * s * (1 - s) / blend_};
    }
    if (tau > duration_ - blend_) {  // slowing down, mirrored
      const double r = (duration_ - tau) / blend_;
      return {end_ - speed_ * blend_ * (r * r * r - 0.5 * r * r * r * r),
              speed_ * r * r * (3 - 2 * r), -speed_ * 6 * r * (1 - r) / blend_};
    }
    return {start_ + speed_ * (0.5 * blend_ + (tau - blend_)), speed_, 0};
  }

 private:
  double start_, end_, duration_, blend_, speed_;
};

class Sine final : public TrajectorySegment {
 public:
  Sine(double start, double amplitude, double period, double phase, double duration, double fade)
      : start_(start), amplitude_(amplitude), omega_(kTwoPi / period), phase_(phase),
        duration_(duration), fade_(fade) {}
  double duration() const override { return duration_; }
  JointSample sample(double tau) const override {
    tau = std::clamp(tau, 0.0, duration_);
    const Shape e = envelope(tau);
    const double s = std::sin(omega_ * tau + phase_), c = std::cos(omega_ * tau + phase_);
    const double A = amplitude_, w = omega_;
    return {start_ + e.p * A * s, e.dp * A * s + e.p * A * w * c,
            e.ddp * A * s + 2 * e.dp * A * w * c - e.p * A * w * w * s};
  }

 private:
  Shape envelope(double tau) const {
    if (tau < fade_) {
      const Shape s = minimumJerk(tau / fade_);
      return {s.p, s.dp / fade_, s.ddp / (fade_ * fade_)};
    }
    if (tau > duration_ - fade_) {
      const Shape s = minimumJerk((duration_ - tau) / fade_);
      return {s.p, -s.dp / fade_, s.ddp / (fade_ * fade_)};
    }
    return {1, 0, 0};
  }
  double start_, amplitude_, omega_, phase_, duration_, fade_;
};

// Clamped cubic spline: second derivatives m_i from the tridiagonal system with zero end slopes.
class Table final : public TrajectorySegment {
 public:
  Table(std::vector<double> t, std::vector<double> y) : t_(std::move(t)), y_(std::move(y)) {
    const std::size_t n = t_.size();
    m_.assign(n, 0.0);
    if (n < 2) return;
    std::vector<double> a(n), b(n), c(n), d(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double hl = i > 0 ? t_[i] - t_[i - 1] : 0.0;
      const double hr = i + 1 < n ? t_[i + 1] - t_[i] : 0.0;
      const double sl = i > 0 ? (y_[i] - y_[i - 1]) / hl : 0.0;  // clamped: end slope 0
      const double sr = i + 1 < n ? (y_[i + 1] - y_[i]) / hr : 0.0;
      a[i] = hl / 6;
      b[i] = (hl + hr) / 3;
      c[i] = hr / 6;
      d[i] = sr - sl;
    }
    for (std::size_t i = 1; i < n; ++i) {  // Thomas algorithm
      const double w = a[i] / b[i - 1];
      b[i] -= w * c[i - 1];
      d[i] -= w * d[i - 1];
    }
    m_[n - 1] = d[n - 1] / b[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) m_[i] = (d[i] - c[i] * m_[i + 1]) / b[i];
  }
  double duration() const override { return t_.back(); }
  JointSample sample(double tau) const override {
    if (t_.size() < 2 || tau <= t_.front()) return {y_.front(), 0, 0};
    if (tau >= t_.back()) return {y_.back(), 0, 0};
    const std::size_t i =
        static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), tau) - t_.begin()) - 1;
    const double h = t_[i + 1] - t_[i], A = (t_[i + 1] - tau) / h, B = (tau - t_[i]) / h;
    const double mi = m_[i], mj = m_[i + 1];
    const double angle = A * y_[i] + B * y_[i + 1] + ((A * A * A - A) * mi + (B * B * B - B) * mj) * h * h / 6;
    const double velocity = (y_[i + 1] - y_[i]) / h + ((1 - 3 * A * A) * mi + (3 * B * B - 1) * mj) * h / 6;
    return {angle, velocity, A * mi + B * mj};
  }

 private:
  std::vector<double> t_, y_, m_;
};

}  // namespace

std::unique_ptr<TrajectorySegment> makeHold(double start, double duration) {
  return std::make_unique<Hold>(start, duration);
}
std::unique_ptr<TrajectorySegment> makeSmoothStep(double start, double end, double duration) {
  return std::make_unique<SmoothStep>(start, end, duration);
}
std::unique_ptr<TrajectorySegment> makeRamp(double start, double end, double duration, double blend) {
  if (!(blend > 0 && blend <= 0.5 * duration))
    throw std::invalid_argument("ramp blend must be in (0, duration/2]");
  return std::make_unique<Ramp>(start, end, duration, blend);
}
std::unique_ptr<TrajectorySegment> makeSine(double start, double amplitude, double period, double phase,
                                            double duration, double fade) {
  if (!(fade > 0 && fade <= 0.5 * duration))
    throw std::invalid_argument("sine fade must be in (0, duration/2]");
  return std::make_unique<Sine>(start, amplitude, period, phase, duration, fade);
}
std::unique_ptr<TrajectorySegment> makeTable(std::vector<double> times, std::vector<double> angles) {
  if (times.size() != angles.size() || times.size() < 2 || times.front() != 0.0)
    throw std::invalid_argument("table needs >= 2 points, equal lengths, times starting at 0");
  for (std::size_t i = 1; i < times.size(); ++i)
    if (!(times[i] > times[i - 1])) throw std::invalid_argument("table times must increase");
  return std::make_unique<Table>(std::move(times), std::move(angles));
}

void JointTrajectory::append(std::unique_ptr<TrajectorySegment> segment) {
  startTimes_.push_back(endTime());
  segments_.push_back(std::move(segment));
}

bool JointTrajectory::isConstant() const {
  return std::none_of(segments_.begin(), segments_.end(),
                      [](const auto& segment) { return segment->moves(); });
}

double JointTrajectory::endTime() const {
  return segments_.empty() ? 0.0 : startTimes_.back() + segments_.back()->duration();
}

double JointTrajectory::endAngle() const {
  return segments_.empty() ? initial_ : segments_.back()->sample(segments_.back()->duration()).angle;
}

JointSample JointTrajectory::sample(double t) const {
  if (segments_.empty() || t <= 0.0) return segments_.empty() ? JointSample{initial_, 0, 0}
                                                             : segments_.front()->sample(0.0);
  if (t >= endTime()) return {endAngle(), 0, 0};
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(startTimes_.begin(), startTimes_.end(), t) -
                               startTimes_.begin()) - 1;
  return segments_[k]->sample(t - startTimes_[k]);
}

}  // namespace ridersim::motion

#pragma once
// A piecewise-linear reference signal r(t) (a speed set-point [m/s] or a yaw-rate command [rad/s])
// with its integral and slope, built from holds, ramps, steps and tables.

#include <utility>
#include <vector>

namespace ridersim::control {

class ReferenceProfile {
 public:
  /// A profile that is zero for all time until pieces are appended (not explicit, so that a settings
  /// struct holding one can be value-initialised with `{}`).
  ReferenceProfile() : ReferenceProfile(0.0) {}
  /// A profile that is `initial` for all time until pieces are appended.
  explicit ReferenceProfile(double initial);

  /// Keep the current value for `duration` [s].
  void hold(double duration);
  /// Change linearly to `target` at `rate` (> 0, units of r per second).
  void rampAtRate(double target, double rate);
  /// Change linearly to `target` over `duration` [s].
  void rampOver(double target, double duration);
  /// Jump to `target` at the current end time.
  void step(double target);
  /// Follow (time, value) points linearly; times relative to the current end, starting at 0.
  void table(const std::vector<double>& times, const std::vector<double>& values);

  double value(double t) const;     ///< r(t); the last value is held after the end
  double slope(double t) const;     ///< dr/dt (0 on holds and after the end; one-sided at knots)
  double integral(double t) const;  ///< ∫₀ᵗ r dτ (r(t) = initial for t < 0 is not integrated)
  double endTime() const { return knots_.back().t; }
  double endValue() const { return knots_.back().v; }
  double maxAbsValue() const;
  /// The (time, value) corners the profile runs through, from t = 0: what it is, for outputs.
  std::vector<std::pair<double, double>> corners() const {
    std::vector<std::pair<double, double>> out;
    for (const Knot& k : knots_) out.emplace_back(k.t, k.v);
    return out;
  }

 private:
  struct Knot {
    double t, v, area;  // area = ∫₀ᵗ r up to this knot
  };
  void addKnot(double t, double v);
  std::size_t segmentAt(double t) const;
  std::vector<Knot> knots_;
};

}  // namespace ridersim::control

#include "control/reference_profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ridersim::control {

ReferenceProfile::ReferenceProfile(double initial) { knots_.push_back({0.0, initial, 0.0}); }

void ReferenceProfile::addKnot(double t, double v) {
  const Knot& last = knots_.back();
  if (t < last.t) throw std::invalid_argument("reference profile knots must not go back in time");
  knots_.push_back({t, v, last.area + 0.5 * (last.v + v) * (t - last.t)});
}

void ReferenceProfile::hold(double duration) { addKnot(endTime() + duration, endValue()); }

void ReferenceProfile::rampAtRate(double target, double rate) {
  if (!(rate > 0)) throw std::invalid_argument("ramp rate must be positive");
  addKnot(endTime() + std::abs(target - endValue()) / rate, target);
}

void ReferenceProfile::rampOver(double target, double duration) { addKnot(endTime() + duration, target); }

void ReferenceProfile::step(double target) { addKnot(endTime(), target); }

void ReferenceProfile::table(const std::vector<double>& times, const std::vector<double>& values) {
  const double start = endTime();
  for (std::size_t i = 0; i < times.size() && i < values.size(); ++i) addKnot(start + times[i], values[i]);
}

std::size_t ReferenceProfile::segmentAt(double t) const {
  // Index of the last knot with time <= t (right-continuous at steps).
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), t,
                                   [](double time, const Knot& k) { return time < k.t; });
  return static_cast<std::size_t>(it - knots_.begin()) - 1;
}

double ReferenceProfile::value(double t) const {
  if (t <= 0.0) return knots_.front().v;
  if (t >= endTime()) return endValue();
  const std::size_t i = segmentAt(t);
  const Knot &a = knots_[i], &b = knots_[i + 1];
  return a.v + (b.v - a.v) * (t - a.t) / (b.t - a.t);
}

double ReferenceProfile::slope(double t) const {
  if (t < 0.0 || t >= endTime()) return 0.0;
  const std::size_t i = segmentAt(t);
  const Knot &a = knots_[i], &b = knots_[i + 1];
  return (b.v - a.v) / (b.t - a.t);
}

double ReferenceProfile::integral(double t) const {
  if (t <= 0.0) return 0.0;
  if (t >= endTime()) return knots_.back().area + endValue() * (t - endTime());
  const std::size_t i = segmentAt(t);
  const Knot& a = knots_[i];
  const double v = value(t);
  return a.area + 0.5 * (a.v + v) * (t - a.t);
}

double ReferenceProfile::maxAbsValue() const {
  double m = 0;
  for (const Knot& k : knots_) m = std::max(m, std::abs(k.v));
  return m;
}

}  // namespace ridersim::control

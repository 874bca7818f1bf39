#include "control/paced_braking.h"

#include <algorithm>
#include <cmath>

namespace ridersim::control {

namespace {

/// A unit change of acceleration at τ = 0, spread by a kernel: the deviation from the kinked
/// profile of the acceleration, speed and position at τ [s] (each the integral of the one before,
/// from −∞).
SpeedReference deviation(double acceleration, double speed, double position) {
  SpeedReference d;
  d.acceleration = acceleration;
  d.speed = speed;
  d.position = position;
  return d;
}

/// Where the exponentials are cut: at ε of the change. A pure exponential never ends, so a stop's
/// release would never reach rest (and an onset would reach back before the profile's start). Cut
/// and lowered by ε, rescaled to reach 1, the spread starts and ends with a continuous acceleration,
/// and the reference is exactly at rest from the release's end on. The cut costs the quasi-static
/// bound (H/g)·ω·ε·Δb at its ends: 0.7 mm/s for the track's 3.5 m/s² at ω = 2 (H ≈ 1 m).
constexpr double kCut = 1e-3;

/// An onset: 0 up to τ₀ = c − ln(1/ε)/ω, then (e^{ω(τ − c)} − ε)/(1 − ε) up to c, then 1. c is where
/// the spread's area equals the kinked step's, c = (1 − ε·ln(1/ε)/(1 − ε))/ω (1/ω uncut), so the
/// followed speed is the profile's own after it.
struct OnsetShape {
  double w, a, c, tau0, end;  // ω [1/s]; 1/(1 − ε); c and τ₀ [s]; the position offset left [s²]

  explicit OnsetShape(double rate)
      : w(rate), a(1 / (1 - kCut)), c((1 - kCut * std::log(1 / kCut) * a) / rate), tau0(c - std::log(1 / kCut) / rate),
        end(spread(c).position) {}

  /// The deviation from the kinked unit ramp at τ₀ ≤ τ ≤ c.
  SpeedReference spread(double tau) const {
    const double e = std::exp(w * (tau - c)), u = tau - tau0, r = std::max(tau, 0.0);
    return deviation(a * (e - kCut) - (tau >= 0 ? 1 : 0), a * ((e - kCut) / w - kCut * u) - r,
                     a * ((e - kCut) / (w * w) - kCut * u / w - 0.5 * kCut * u * u) - 0.5 * r * r);
  }
  SpeedReference at(double tau) const {
    if (tau < tau0) return deviation(0, 0, 0);
    if (tau < c) return spread(tau);
    return deviation(0, 0, end);
  }
};

/// A release: the onset reversed in time and sign. Its deviation's acceleration is minus the onset's
/// at −τ, its speed the onset's at −τ, and its position what the onset has yet to gain after −τ.
SpeedReference releaseKernel(double tau, const OnsetShape& onset) {
  const SpeedReference mirror = onset.at(-tau);
  return deviation(-mirror.acceleration, mirror.speed, onset.end - mirror.position);
}

SpeedReference pacedKernel(double tau, const OnsetShape& onset, bool isOnset) {
  return isOnset ? onset.at(tau) : releaseKernel(tau, onset);
}

/// The S-curve's centred window of width T (profile_s_curve.h), as the same deviation.
SpeedReference windowKernel(double tau, double T) {
  const double h = 0.5 * T;
  if (T <= 0 || tau < -h) return deviation(0, 0, 0);
  if (tau < 0) {
    const double u = tau + h;
    return deviation(u / T, u * u / (2 * T), u * u * u / (6 * T));
  }
  if (tau < h) {
    const double u = h - tau;
    return deviation(-u / T, u * u / (2 * T), T * T / 24 - u * u * u / (6 * T));
  }
  return deviation(0, 0, T * T / 24);
}

/// The part of a segment's slope that slows the vehicle toward rest [m/s²] (0 if it speeds it up).
double brakingPart(double slope, double meanSpeed) { return slope * meanSpeed < 0 ? slope : 0.0; }

}  // namespace

PacedBraking::PacedBraking(const ReferenceProfile& profile, double rate, double window)
    : rate_(rate), window_(window) {
  if (rate <= 0) return;
  // Segments of non-zero length between the profile's corners (a step changes the speed only).
  struct Segment {
    double start, end, slope, meanSpeed;
  };
  std::vector<Segment> segments;
  const auto corners = profile.corners();
  for (std::size_t k = 0; k + 1 < corners.size(); ++k) {
    const auto &[t0, v0] = corners[k];
    const auto &[t1, v1] = corners[k + 1];
    if (t1 > t0) segments.push_back({t0, t1, (v1 - v0) / (t1 - t0), 0.5 * (v0 + v1)});
  }
  if (segments.empty()) return;
  double before = 0;  // no braking before the profile nor after its end
  for (std::size_t k = 0; k <= segments.size(); ++k) {
    const double after = k < segments.size() ? brakingPart(segments[k].slope, segments[k].meanSpeed) : 0.0;
    const double t = k < segments.size() ? segments[k].start : segments.back().end;
    if (after != before) corners_.push_back({t, after - before, std::abs(after) > std::abs(before)});
    before = after;
  }
}

SpeedReference PacedBraking::correction(double t) const {
  SpeedReference sum;
  if (corners_.empty()) return sum;
  const OnsetShape shape(rate_);  // the spread's constants, the same for every corner
  for (const Corner& c : corners_) {
    const double tau = t - c.t;
    const SpeedReference paced = pacedKernel(tau, shape, c.onset);
    const SpeedReference window = windowKernel(tau, window_);
    sum.acceleration += c.change * (paced.acceleration - window.acceleration);
    sum.speed += c.change * (paced.speed - window.speed);
    // Positions from t = 0, as the S-curve's: the kernels' integrals from −∞ less their value at 0.
    const SpeedReference pacedAtStart = pacedKernel(-c.t, shape, c.onset);
    const SpeedReference windowAtStart = windowKernel(-c.t, window_);
    sum.position += c.change * ((paced.position - pacedAtStart.position) - (window.position - windowAtStart.position));
  }
  return sum;
}

}  // namespace ridersim::control

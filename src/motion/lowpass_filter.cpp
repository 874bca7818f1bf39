#include "motion/lowpass_filter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ridersim::motion {

namespace {

/// Winter's correction of a 2nd-order Butterworth's cutoff for a forward-backward pair.
constexpr double kDualPassCorrection = 0.802;
constexpr double kPi = 3.14159265358979323846;

struct Biquad {
  double b0, b1, b2, a1, a2;
};

/// 2nd-order Butterworth low-pass by the bilinear transform with a prewarped cutoff.
Biquad butterworth(double rate, double cutoff) {
  const double K = std::tan(kPi * cutoff / rate);
  const double norm = 1.0 / (1.0 + std::sqrt(2.0) * K + K * K);
  const double b0 = K * K * norm;
  return {b0, 2 * b0, b0, 2 * (K * K - 1) * norm, (1 - std::sqrt(2.0) * K + K * K) * norm};
}

/// One pass, started at rest at x[0] (unit DC gain: the steady state of a constant input is itself).
void pass(const Biquad& f, std::vector<double>& x) {
  double x1 = x.front(), x2 = x.front(), y1 = x.front(), y2 = x.front();
  for (double& v : x) {
    const double y = f.b0 * v + f.b1 * x1 + f.b2 * x2 - f.a1 * y1 - f.a2 * y2;
    x2 = x1;
    x1 = v;
    y2 = y1;
    y1 = y;
    v = y;
  }
}

}  // namespace

double maxLowpassCutoff(double rate) { return 0.5 * rate * kDualPassCorrection; }

std::vector<double> lowpassZeroLag(const std::vector<double>& samples, double rate, double cutoff) {
  if (!(cutoff > 0 && cutoff < maxLowpassCutoff(rate)))
    throw std::invalid_argument("low-pass cutoff must be in (0, Nyquist * 0.802)");
  const std::size_t n = samples.size();
  if (n < 2) return samples;
  // Pad by about three time constants of the filter, at most the signal's own length.
  const std::size_t pad = std::min(n - 1, static_cast<std::size_t>(std::ceil(3.0 * rate / cutoff)));
  std::vector<double> x;
  x.reserve(n + 2 * pad);
  for (std::size_t i = pad; i >= 1; --i) x.push_back(2 * samples.front() - samples[i]);
  x.insert(x.end(), samples.begin(), samples.end());
  for (std::size_t i = 1; i <= pad; ++i) x.push_back(2 * samples.back() - samples[n - 1 - i]);
  const Biquad f = butterworth(rate, cutoff / kDualPassCorrection);
  pass(f, x);
  std::reverse(x.begin(), x.end());
  pass(f, x);
  std::reverse(x.begin(), x.end());
  return std::vector<double>(x.begin() + static_cast<std::ptrdiff_t>(pad), x.begin() + static_cast<std::ptrdiff_t>(pad + n));
}

}  // namespace ridersim::motion

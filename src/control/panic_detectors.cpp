#include "control/panic_detectors.h"

#include <algorithm>
#include <limits>

#include "control/safety_detector.h"

namespace ridersim::control {

namespace {
// Samples are at multiples of the controller period, computed as count·period: a window end may sit a
// rounding error beside a sample.
constexpr double kTimeSlack = 1e-9;  // [s]
constexpr double kNone = -std::numeric_limits<double>::infinity();
}  // namespace

PanicDetectors::PanicDetectors(PanicDetectorSettings settings) : settings_(settings) {}

double PanicDetectors::threshold(PanicDetectorKind k) const {
  switch (k) {
    case PanicDetectorKind::Absolute: return settings_.forceRiseThreshold;
    case PanicDetectorKind::Relative: return settings_.relativeRiseThreshold;
    case PanicDetectorKind::Rate: return settings_.forceRateThreshold;
  }
  return 0;
}

std::vector<PanicDetectorKind> PanicDetectors::sample(double t, double force) {
  const double rise = force - settings_.staticForce;
  // dF/dt over the window: from the earliest kept sample at or after t - window; none until a whole
  // window has been seen.
  forces_.emplace_back(t, force);
  while (forces_.size() > 1 && forces_[1].first <= t - settings_.forceRateWindow + kTimeSlack) forces_.pop_front();
  const double span = t - forces_.front().first;
  const bool windowFull = span >= settings_.forceRateWindow - kTimeSlack;
  const double rate = windowFull ? (force - forces_.front().second) / span : kNone;
  // The smallest rate over the last debounce window: at or above a threshold iff the rate has stayed
  // there for the whole debounce.
  rates_.emplace_back(t, rate);
  while (rates_.size() > 1 && rates_[1].first <= t - settings_.forceRateDebounce + kTimeSlack) rates_.pop_front();
  const bool debounceFull = t - rates_.front().first >= settings_.forceRateDebounce - kTimeSlack;
  double heldRate = kNone;
  if (debounceFull)
    for (const auto& r : rates_) heldRate = heldRate == kNone ? r.second : std::min(heldRate, r.second);

  const std::array<double, 3> statistic{rise, settings_.staticForce > 0 ? rise / settings_.staticForce : kNone,
                                        heldRate};
  std::vector<PanicDetectorKind> fired;
  for (PanicDetectorKind k : kPanicDetectors) {
    const int i = static_cast<int>(k);
    PanicDetectorRecord& r = records_[i];
    r.statistic = statistic[i];
    if (statistic[i] == kNone) continue;
    r.peak = std::max(r.peak, statistic[i]);
    const SampledExcess now{t, statistic[i] - threshold(k)};
    const SampledExcess before = last_[i] ? SampledExcess{last_[i]->first, last_[i]->second} : now;
    last_[i] = std::make_pair(t, now.value);
    if (now.value >= 0 && !r.fireTime) {
      r.fireTime = crossingTime(before, now);
      r.valueAtFire = statistic[i];
      fired.push_back(k);
    }
  }
  return fired;
}

}  // namespace ridersim::control

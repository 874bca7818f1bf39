#pragma once
// The panic detectors: three statistics of the downward force F(t) the driver exerts on the platform,
// each compared with its own threshold, read at the controller's samples.
//
// - absolute: the rise F - F_static above standing [N] (the paper's, 150 N: Fig. 18);
// - relative: the rise as a share of the standing force, (F - F_static) / F_static [1] (a threshold
//   that scales with the rider: the crouch's rise is proportional to body mass, scenarios/studies/README.md);
// - rate: dF/dt [N/s], the force's change over a short window (a finite difference, which filters
//   the sample-to-sample noise), that must stay at or above its threshold for a debounce time.
//
// All three are evaluated at every sample of every run, whether or not they act: for each the peak of
// its statistic and the time it would have fired (crossing interpolated between the two samples that
// bracket it) are kept. Each is defined so that "fires with threshold x" is exactly "x <= peak": for
// the rate detector the statistic is the smallest rate over the last debounce window, so its peak is
// the largest rate that was held for the whole debounce. One run per rider then gives the detection
// and false-alarm rates for every threshold (the trade-off curve) without running again.
//
// Pure arithmetic, no Simbody: the SafetyDetector handler feeds it.

#include <array>
#include <deque>
#include <optional>
#include <utility>

#include "core/fields.h"
#include "core/named_enum.h"

namespace ridersim::control {

enum class PanicDetectorKind { Absolute = 0, Relative = 1, Rate = 2 };

}  // namespace ridersim::control

namespace ridersim {

template <>
struct EnumNames<control::PanicDetectorKind> {
  static constexpr std::array<std::pair<control::PanicDetectorKind, std::string_view>, 3> table{
      {{control::PanicDetectorKind::Absolute, "absolute"},
       {control::PanicDetectorKind::Relative, "relative"},
       {control::PanicDetectorKind::Rate, "rate"}}};
};

}  // namespace ridersim

namespace ridersim::control {

inline constexpr PanicDetectorKind kPanicDetectors[] = {PanicDetectorKind::Absolute, PanicDetectorKind::Relative,
                                                        PanicDetectorKind::Rate};

/// The detectors' thresholds (keys of a scenario's `safety` section) and the standing force they are
/// measured from.
struct PanicDetectorSettings {
  double forceRiseThreshold = 150;      ///< absolute: rise of the platform force above standing [N]
  double relativeRiseThreshold = 0.20;  ///< relative: the rise as a share of the standing force [1]
  double forceRateThreshold = 1500;     ///< rate: dF/dt [N/s]
  double forceRateWindow = 0.02;        ///< rate: the finite difference's span [s]
  double forceRateDebounce = 0.03;      ///< rate: how long dF/dt must stay at or above its threshold [s]
  double staticForce = 0;               ///< F_static [N], measured standing still (not a setting)

  template <class V>
  void fields(V& v) {
    using fields::Info;
    using yaml::Range;
    // The crouch of scenario D raises the platform force by 0.26-0.50 of body weight, 30-250 N (scenarios/studies/README.md).
    v.number(Info{"force_rise_threshold_N", "absolute detector: rise of the platform force above standing"}.in("N")
                 .within(Range::closed(1, 1e4)), forceRiseThreshold);
    v.number(Info{"force_rise_threshold_percent_standing", "relative detector: the rise as a share of standing"}
                 .in("%", 0.01).within(Range::closed(1, 200)), relativeRiseThreshold);
    v.number(Info{"force_rate_threshold_N_per_s", "rate detector: dF/dt"}.in("N/s").within(Range::closed(10, 1e5)),
             forceRateThreshold);
    v.number(Info{"force_rate_window_s", "rate detector: the finite difference's span"}.in("s")
                 .within(Range::closed(0.001, 0.5)), forceRateWindow);
    v.number(Info{"force_rate_debounce_s", "rate detector: how long dF/dt must stay above its threshold"}.in("s")
                 .within(Range::closed(0, 0.5)), forceRateDebounce);
  }
};

/// One detector's record over a run.
struct PanicDetectorRecord {
  double statistic = 0;            ///< at the last sample, in the detector's unit
  double peak = -1e300;            ///< largest statistic so far
  std::optional<double> fireTime;  ///< when it would have fired (crossing, interpolated) [s]
  double valueAtFire = 0;          ///< the statistic at the sample that saw the trip
};

class PanicDetectors {
 public:
  explicit PanicDetectors(PanicDetectorSettings settings);

  /// Takes the platform force `force` [N] at time `t` [s] (increasing); returns the detectors that
  /// fired at this sample (first trip of each), in table order.
  std::vector<PanicDetectorKind> sample(double t, double force);

  const PanicDetectorRecord& record(PanicDetectorKind k) const { return records_[static_cast<int>(k)]; }
  double threshold(PanicDetectorKind k) const;
  const PanicDetectorSettings& settings() const { return settings_; }

 private:
  PanicDetectorSettings settings_;
  std::array<PanicDetectorRecord, 3> records_;
  std::array<std::optional<std::pair<double, double>>, 3> last_;  // (time, statistic - threshold)
  std::deque<std::pair<double, double>> forces_;  // (t, F) over the rate window
  std::deque<std::pair<double, double>> rates_;   // (t, dF/dt) over the debounce window
};

}  // namespace ridersim::control

#pragma once
// The panic detectors: three statistics of the downward force F(t) the driver exerts on the platform,
// each compared with its own threshold, read at the controller's samples.
//
// - absolute: the rise F - F_static above standing [N] (the paper's, 150 N: Fig. 18);
// - relative: the rise as a share of the standing force, (F - F_static) / F_static [1] (a threshold
//   that scales with the rider: the crouch's rise is proportional to body mass, README);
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

#include "core/named_enum.h"

namespace ridersim {

enum class PanicDetectorKind { Absolute = 0, Relative = 1, Rate = 2 };

template <>
struct EnumNames<PanicDetectorKind> {
  static constexpr std::array<std::pair<PanicDetectorKind, std::string_view>, 3> table{
      {{PanicDetectorKind::Absolute, "absolute"},
       {PanicDetectorKind::Relative, "relative"},
       {PanicDetectorKind::Rate, "rate"}}};
};

inline constexpr PanicDetectorKind kPanicDetectors[] = {PanicDetectorKind::Absolute, PanicDetectorKind::Relative,
                                                        PanicDetectorKind::Rate};

struct PanicDetectorSettings {
  double absoluteRise = 150;     ///< [N]
  double relativeRise = 0.20;    ///< share of the standing force [1]
  double rate = 1500;            ///< [N/s]
  double rateWindow = 0.02;      ///< the finite difference's span [s]
  double rateDebounce = 0.03;    ///< how long the rate must stay at or above its threshold [s]
  double staticForce = 0;        ///< F_static [N], measured standing still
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

}  // namespace ridersim

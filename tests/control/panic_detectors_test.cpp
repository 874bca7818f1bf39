// PanicDetectors with scripted platform forces sampled at 1 kHz, as the controller samples them: each
// detector fires once at its interpolated crossing, the relative one scales with the standing force,
// the rate detector's debounce rejects a short spike whose rate passes twice its threshold, and for
// every detector "fires with threshold x" is exactly "x <= its recorded peak" (what lets one run per
// rider give the whole trade-off curve). Every expected value is worked out from the definitions in
// control/panic_detectors.h.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "control/panic_detectors.h"

namespace ridersim {
namespace {

constexpr double kSamplePeriod = 1e-3;  // [s]

control::PanicDetectorSettings settings(double staticForce) {
  control::PanicDetectorSettings s;
  s.forceRiseThreshold = 150;
  s.relativeRiseThreshold = 0.20;
  s.forceRateThreshold = 1500;
  s.forceRateWindow = 0.020;
  s.forceRateDebounce = 0.030;
  s.staticForce = staticForce;
  return s;
}

/// Feeds F(t) = staticForce + rise(t) at the samples j·kSamplePeriod, j = 0..last.
control::PanicDetectors feed(const control::PanicDetectorSettings& s, const std::function<double(double)>& rise, int last) {
  control::PanicDetectors d(s);
  for (int j = 0; j <= last; ++j) d.sample(j * kSamplePeriod, s.staticForce + rise(j * kSamplePeriod));
  return d;
}

TEST(PanicDetectors, AbsoluteAndRelativeFireAtTheirInterpolatedCrossings) {
  // Guards the thresholds and the crossing time: firing early (at the sample before) or late shows.
  // A ramp of 2000 N/s from 0.1003 s on a 700 N rider: the rise reaches 150 N at 0.1753 s and 20 % of
  // 700 N = 140 N at 0.1703 s, each between two samples on the ramp (linear: interpolated exactly).
  const double t0 = 0.1003, slope = 2000;
  const control::PanicDetectors d =
      feed(settings(700), [=](double t) { return t < t0 ? 0.0 : slope * (t - t0); }, 300);
  const control::PanicDetectorRecord& a = d.record(control::PanicDetectorKind::Absolute);
  const control::PanicDetectorRecord& r = d.record(control::PanicDetectorKind::Relative);
  ASSERT_TRUE(a.fireTime && r.fireTime);
  EXPECT_NEAR(*a.fireTime, t0 + 150 / slope, 1e-12);
  EXPECT_NEAR(*r.fireTime, t0 + 140 / slope, 1e-12);
  EXPECT_NEAR(a.peak, slope * (0.300 - t0), 1e-9);
  EXPECT_NEAR(r.peak, slope * (0.300 - t0) / 700, 1e-12);
}

TEST(PanicDetectors, TheRelativeThresholdScalesWithTheRider) {
  // Guards the relative statistic's division by the standing force.
  // The same 120 N rise (below the absolute 150 N) is 30 % of a 400 N rider's standing force and 12 %
  // of a 1000 N rider's: the relative detector (20 %) fires for the light rider only.
  const auto rise = [](double t) { return t < 0.05 ? 0.0 : std::min(120.0, 4000 * (t - 0.05)); };
  const control::PanicDetectors light = feed(settings(400), rise, 200), heavy = feed(settings(1000), rise, 200);
  EXPECT_FALSE(light.record(control::PanicDetectorKind::Absolute).fireTime);
  EXPECT_FALSE(heavy.record(control::PanicDetectorKind::Absolute).fireTime);
  ASSERT_TRUE(light.record(control::PanicDetectorKind::Relative).fireTime);
  EXPECT_NEAR(*light.record(control::PanicDetectorKind::Relative).fireTime, 0.05 + 80 / 4000.0, 1e-12);  // 0.2·400 N
  EXPECT_FALSE(heavy.record(control::PanicDetectorKind::Relative).fireTime);
  EXPECT_NEAR(light.record(control::PanicDetectorKind::Relative).peak, 0.30, 1e-12);
  EXPECT_NEAR(heavy.record(control::PanicDetectorKind::Relative).peak, 0.12, 1e-12);
}

TEST(PanicDetectors, RateFiresAfterTheDebounceOnASustainedRise) {
  // Guards the rate's window (the finite difference's span) and the debounce's hold time.
  // From t0 the force rises at 3000 N/s. Over a 20 ms window the estimate is 3000·(t - t0)/20 ms until
  // the window lies on the ramp: it reaches 1500 N/s at t0 + 10 ms, and has stayed there for the 30 ms
  // debounce at t0 + 40 ms. The held statistic (the window's minimum) is the estimate 30 ms earlier,
  // linear there: the crossing is interpolated exactly.
  const double t0 = 0.100;
  const control::PanicDetectors d = feed(settings(700), [=](double t) { return t < t0 ? 0.0 : 3000 * (t - t0); }, 250);
  const control::PanicDetectorRecord& r = d.record(control::PanicDetectorKind::Rate);
  ASSERT_TRUE(r.fireTime);
  EXPECT_NEAR(*r.fireTime, t0 + 0.040, 1e-9);
  EXPECT_NEAR(r.peak, 3000, 1e-6);
}

TEST(PanicDetectors, TheDebounceRejectsAShortSpike) {
  // Guards the debounce: without it, the spike's 3000 N/s would fire.
  // A 20 ms ramp at 3000 N/s (60 N), then flat: the 20 ms estimate is a triangle, 0 at t0, 3000 N/s at
  // t0 + 20 ms, 0 again at t0 + 40 ms: twice the threshold at its top. The largest minimum over any
  // 30 ms window is at the triangle's flanks 15 ms either side of the top: 3000·5/20 = 750 N/s, half
  // the threshold: no trip.
  const double t0 = 0.100;
  const control::PanicDetectors d =
      feed(settings(700), [=](double t) { return std::clamp(3000 * (t - t0), 0.0, 60.0); }, 250);
  const control::PanicDetectorRecord& r = d.record(control::PanicDetectorKind::Rate);
  EXPECT_FALSE(r.fireTime);
  EXPECT_NEAR(r.peak, 750, 1e-6);
}

TEST(PanicDetectors, FiresWithAThresholdExactlyWhenTheThresholdIsAtMostThePeak) {
  // A crouch-like force (dip, then a rise that overshoots and settles) with deterministic
  // sample-to-sample noise: each detector's recorded peak separates the thresholds that fire from
  // those that do not, to 1e-9 of the peak.
  const auto rise = [](double t) {
    const double crouch = t < 0.2 ? 0.0 : 180 * (1 - std::exp(-(t - 0.2) / 0.08)) * std::sin(std::min(t - 0.2, 0.3) * 6);
    return crouch + 3 * std::sin(t * 7919);
  };
  const control::PanicDetectorSettings base = settings(650);
  const control::PanicDetectors measured = feed(base, rise, 800);
  for (control::PanicDetectorKind k : control::kPanicDetectors) {
    const double peak = measured.record(k).peak;
    for (double factor : {1 - 1e-9, 1 + 1e-9}) {
      control::PanicDetectorSettings s = base;
      (k == control::PanicDetectorKind::Absolute   ? s.forceRiseThreshold
       : k == control::PanicDetectorKind::Relative ? s.relativeRiseThreshold
                                          : s.forceRateThreshold) =
          peak * factor;
      EXPECT_EQ(feed(s, rise, 800).record(k).fireTime.has_value(), factor < 1) << nameOf(k) << " x" << factor;
    }
  }
}

}  // namespace
}  // namespace ridersim

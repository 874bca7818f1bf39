#pragma once
// The panic detectors' fire-rate curves of a study: for each detector, the share of runs in which it
// would fire, against its threshold. A detector with threshold x fires in a run exactly when x is at
// most the run's peak statistic (control/panic_detectors.h; the sweep's `<detector>_peak_<unit>`
// columns), so the runs of one study, each recorded once with no detector acting, give the whole curve.
// In a normal-riding study the curve is the false-alarm rate, in a panic study the detection rate;
// read together they are the trade-off (scenarios/studies/README.md, "Which panic detector?"). One curve per value of a
// grouping column (e.g. the crouch's motion file), so that a study mixing both shows both.

#include <string>
#include <vector>

namespace ridersim::study {

/// The share of a group's runs that fire, a step function of the threshold: `points` are its corners
/// in increasing threshold, (x, share of runs with peak >= x), two per distinct peak.
struct FireRateCurve {
  std::string group;                             ///< the grouping column's value ("all runs": no grouping)
  std::size_t runs = 0;                          ///< runs in the group (a run without a peak never fires)
  std::vector<std::pair<double, double>> points; ///< (threshold in the detector's unit, share in [0, 1])
};

struct DetectorCurves {
  std::string detector;    ///< "absolute", "relative", "rate"
  std::string peakColumn;  ///< the sweep column the curves come from
  std::string unit;        ///< the threshold's unit, as the column spells it ("N", "share_of_standing")
  std::vector<FireRateCurve> curves;
};

/// Curves for every detector whose peak column is in `table` (row 0: the header), grouped by
/// `groupColumn` (empty or absent: one group). Rows whose `status` is not "complete" or "fell" are left
/// out: a failed run recorded nothing to count.
std::vector<DetectorCurves> detectorCurves(const std::vector<std::vector<std::string>>& table,
                                           const std::string& groupColumn);

/// The share of `peaks` at or above `threshold` (what a curve's step function gives there).
double fireShare(const std::vector<double>& peaks, std::size_t runs, double threshold);

}  // namespace ridersim::study

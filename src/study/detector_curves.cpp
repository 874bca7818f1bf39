#include "study/detector_curves.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <optional>

#include "control/panic_detectors.h"
#include "study/sweep_table.h"

namespace ridersim::study {

namespace {

FireRateCurve curveOf(std::string group, std::vector<double> peaks, std::size_t runs) {
  FireRateCurve c;
  c.group = std::move(group);
  c.runs = runs;
  std::sort(peaks.begin(), peaks.end());
  // Just above the k-th smallest peak, the runs with a larger one fire: the step's two corners.
  for (std::size_t k = 0; k < peaks.size(); ++k) {
    if (k + 1 < peaks.size() && peaks[k + 1] == peaks[k]) continue;  // one step per distinct peak
    const double x = peaks[k];
    c.points.emplace_back(x, fireShare(peaks, runs, x));
    const auto above = static_cast<double>(peaks.end() - std::upper_bound(peaks.begin(), peaks.end(), x));
    c.points.emplace_back(x, above / static_cast<double>(runs));
  }
  return c;
}

}  // namespace

double fireShare(const std::vector<double>& peaks, std::size_t runs, double threshold) {
  if (runs == 0) return 0;
  const auto n = std::count_if(peaks.begin(), peaks.end(), [&](double p) { return p >= threshold; });
  return static_cast<double>(n) / static_cast<double>(runs);
}

std::vector<DetectorCurves> detectorCurves(const std::vector<std::vector<std::string>>& table,
                                           const std::string& groupColumn) {
  std::vector<DetectorCurves> out;
  if (table.empty()) return out;
  const std::vector<std::string>& header = table.front();
  const int status = columnOf(header, "status"), group = columnOf(header, groupColumn);
  for (control::PanicDetectorKind kind : control::kPanicDetectors) {
    DetectorCurves d;
    d.detector = std::string(nameOf(kind));
    const int peak = columnStartingWith(header, d.detector + "_peak_");
    if (peak < 0) continue;
    d.peakColumn = header[peak];
    d.unit = d.peakColumn.substr(d.detector.size() + std::string("_peak_").size());
    std::map<std::string, std::pair<std::vector<double>, std::size_t>> groups;  // peaks, runs
    for (std::size_t r = 1; r < table.size(); ++r) {
      const std::vector<std::string>& row = table[r];
      if (!simulated(row, status)) continue;
      auto& [peaks, runs] = groups[group >= 0 ? row[group] : "all runs"];
      ++runs;
      if (!row[peak].empty()) peaks.push_back(std::strtod(row[peak].c_str(), nullptr));
    }
    for (auto& [name, g] : groups) d.curves.push_back(curveOf(name, std::move(g.first), g.second));
    if (!d.curves.empty()) out.push_back(std::move(d));
  }
  return out;
}

}  // namespace ridersim::study

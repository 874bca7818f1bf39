#include "study/detector_table.h"

#include <algorithm>

#include <fmt/format.h>

#include "control/panic_detectors.h"

namespace ridersim::study {

namespace {

/// One run's record of one detector, read from its sweep row.
struct DetectorReading {
  std::optional<double> peak, fireTime, mass;
};

/// The columns of one detector (and the rider's mass) in one table's header.
struct DetectorColumns {
  int status = -1, peak = -1, fire = -1, mass = -1;
  bool found() const { return peak >= 0; }
  std::optional<double> at(const std::vector<std::string>& row, int column) const {
    double v = 0;
    if (column < 0 || column >= static_cast<int>(row.size()) || !numberIn(row[column], v)) return std::nullopt;
    return v;
  }
  DetectorReading read(const std::vector<std::string>& row) const { return {at(row, peak), at(row, fire), at(row, mass)}; }
};

DetectorColumns columnsOf(const std::vector<std::string>& header, const std::string& detector) {
  return {columnOf(header, "status"), columnStartingWith(header, detector + "_peak_"),
          columnOf(header, detector + "_would_fire_time_s"), columnOf(header, "driver_mass_kg")};
}

void keepMax(std::optional<double>& m, std::optional<double> v) {
  if (v) m = m ? std::max(*m, *v) : *v;
}
void keepMin(std::optional<double>& m, std::optional<double> v) {
  if (v) m = m ? std::min(*m, *v) : *v;
}

/// Each simulated row's reading of `detector` in `tables`; `unit` set from the first table that has it.
std::vector<DetectorReading> readingsOf(const std::vector<SweepTable>& tables, const std::string& detector,
                                        std::string& unit) {
  std::vector<DetectorReading> out;
  for (const SweepTable& t : tables) {
    if (t.empty()) continue;
    const DetectorColumns c = columnsOf(t.front(), detector);
    if (!c.found()) continue;
    if (unit.empty()) unit = t.front()[c.peak].substr(detector.size() + std::string("_peak_").size());
    for (std::size_t r = 1; r < t.size(); ++r)
      if (simulated(t[r], c.status)) out.push_back(c.read(t[r]));
  }
  return out;
}

void countNormal(DetectorRow& row, const std::vector<DetectorReading>& normal) {
  row.falseAlarms.of = normal.size();
  for (const DetectorReading& r : normal) {
    if (r.fireTime) ++row.falseAlarms.n;
    keepMax(row.largestNormal, r.peak);
  }
}

/// A miss is a run in which the detector never fires. A trip before the panic is counted apart: the
/// recording keeps a detector's first crossing only, so it cannot tell whether it fired at the panic too.
bool missed(const DetectorReading& r) { return !r.fireTime; }

bool light(const DetectorReading& r, const DetectorTableSpec& spec) { return r.mass && *r.mass < spec.lightMass; }

void countPanic(DetectorRow& row, const std::vector<DetectorReading>& panic, const DetectorTableSpec& spec) {
  row.firedBeforePanic.of = row.misses.of = panic.size();
  for (const DetectorReading& r : panic) {
    keepMin(row.smallestPanic, r.peak);
    if (r.fireTime && *r.fireTime < spec.panicStart) ++row.firedBeforePanic.n;
    if (missed(r)) ++row.misses.n;
    if (r.fireTime && *r.fireTime >= spec.panicStart) {
      keepMin(row.minDelay, *r.fireTime - spec.panicStart);
      keepMax(row.maxDelay, *r.fireTime - spec.panicStart);
    }
  }
}

/// The light riders' misses, over the population's panic runs and the light riders' own.
void countLight(DetectorRow& row, const std::vector<DetectorReading>& runs, const DetectorTableSpec& spec) {
  for (const DetectorReading& r : runs) {
    if (!light(r, spec)) continue;
    ++row.lightMisses.of;
    if (missed(r)) ++row.lightMisses.n;
  }
}

std::string countText(const Count& c) { return fmt::format("{}/{}", c.n, c.of); }

/// A statistic with its unit as a reader writes it ("N_per_s" -> "N/s"; a share of standing: bare).
std::string valueText(const std::optional<double>& v, std::string unit) {
  if (!v) return "-";
  if (unit.find("share") != std::string::npos) return fmt::format("{:.3f}", *v);
  if (const std::size_t at = unit.find("_per_"); at != std::string::npos) unit.replace(at, 5, "/");
  return fmt::format("{:.4g} {}", *v, unit);
}

}  // namespace

std::vector<DetectorRow> detectorTable(const DetectorStudies& studies, const DetectorTableSpec& spec) {
  std::vector<DetectorRow> rows;
  for (control::PanicDetectorKind kind : control::kPanicDetectors) {
    DetectorRow row;
    row.detector = std::string(nameOf(kind));
    const std::vector<DetectorReading> n = readingsOf(studies.normal, row.detector, row.unit);
    const std::vector<DetectorReading> p = readingsOf(studies.panic, row.detector, row.unit);
    const std::vector<DetectorReading> l = readingsOf(studies.lightPanic, row.detector, row.unit);
    if (row.unit.empty()) continue;  // no table recorded it
    countNormal(row, n);
    countPanic(row, p, spec);
    countLight(row, p, spec);
    countLight(row, l, spec);
    rows.push_back(row);
  }
  return rows;
}

std::string detectorTableMarkdown(const std::vector<DetectorRow>& rows, const DetectorTableSpec& spec) {
  std::string out = fmt::format(
      "| detector | false alarms, normal riding | fired before the panic | misses, panic | misses, riders below "
      "{:g} kg | delay from panic start | largest normal-riding statistic | smallest panic statistic |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- |\n",
      spec.lightMass);
  for (const DetectorRow& r : rows) {
    const std::string delay =
        r.minDelay ? fmt::format("{:.2f}–{:.2f} s", *r.minDelay, *r.maxDelay) : std::string("-");
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", r.detector, countText(r.falseAlarms),
                       countText(r.firedBeforePanic), countText(r.misses), countText(r.lightMisses), delay,
                       valueText(r.largestNormal, r.unit), valueText(r.smallestPanic, r.unit));
  }
  return out;
}

}  // namespace ridersim::study

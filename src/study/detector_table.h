#pragma once
// The panic detectors judged across studies: false alarms in normal-riding studies, detections and
// misses in panic studies, from the sweep.csv of each (every run recorded every detector's peak and
// would-fire time with no detector acting: scenarios/studies/README.md, "Which panic detector?"). One study's own curves
// are in its report (study/detector_curves.h); this is the table over several (`ridersim detectors`).

#include <optional>
#include <string>
#include <vector>

#include "study/sweep_table.h"

namespace ridersim::study {

/// Which runs count as what, and when the panic began.
struct DetectorTableSpec {
  double panicStart = 3;   ///< [s] a panic study's crouch start: a trip before it is not a detection
  double lightMass = 55;   ///< [kg] riders below this are counted apart (driver_mass_kg)
};

/// How many runs of `of`.
struct Count {
  std::size_t n = 0, of = 0;
};

/// One detector over the studies, at the threshold each run was configured with.
struct DetectorRow {
  std::string detector;            ///< "absolute", "relative", "rate"
  std::string unit;                ///< its statistic's unit as the sweep spells it ("N", "share_of_standing")
  Count falseAlarms;               ///< normal-riding runs in which it would fire
  Count firedBeforePanic;          ///< panic runs in which it would fire before the panic starts
  Count misses;                    ///< panic runs in which it would never fire (an early trip is not a miss)
  Count lightMisses;               ///< ... of riders below the light mass
  std::optional<double> minDelay, maxDelay;  ///< [s] from the panic's start to the trip
  std::optional<double> largestNormal;       ///< its largest statistic in normal riding
  std::optional<double> smallestPanic;       ///< its smallest statistic in a panic run
};

/// The studies a table is made of.
struct DetectorStudies {
  std::vector<SweepTable> normal;  ///< normal riding: every trip is a false alarm
  std::vector<SweepTable> panic;   ///< a panic at DetectorTableSpec::panicStart
  /// Panic studies of extra light riders: counted in the light riders' misses only, so that they do not
  /// weigh in the population's miss rate.
  std::vector<SweepTable> lightPanic;
};

/// A row per detector found in the tables (its `<detector>_peak_<unit>` column). Rows whose run was
/// not simulated (failed, interrupted) are left out.
std::vector<DetectorRow> detectorTable(const DetectorStudies& studies, const DetectorTableSpec& spec);

/// The rows as a Markdown table.
std::string detectorTableMarkdown(const std::vector<DetectorRow>& rows, const DetectorTableSpec& spec);

}  // namespace ridersim::study

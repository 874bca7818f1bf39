#pragma once
// The figures of a run, drawn like the paper's (section VI): speed and set-point (Figs. 9, 15, 19),
// chassis pitch (Figs. 10, 16, 21), driver joint angles (Fig. 11), driver COM (Figs. 12, 17, 20),
// force on the platform with the safety threshold and the trigger (Figs. 13, 18), wheel torques
// (Fig. 14) and the main joint loads. Read from the run's CSV files, written to plots/.

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "report/html_report.h"
#include "report/plot.h"

namespace ridersim::report {

/// What the figures mark besides the recorded columns.
struct RunPlotMarks {
  double staticPlatformForce = 0;          ///< [N]
  std::optional<double> forceThreshold;    ///< rise that trips the safety state [N]; none: not shown
  std::optional<double> triggerTime;       ///< [s]
  std::optional<double> maxBrakingPitch;   ///< [deg], shown as ± lines
};

struct RunPlotsResult {
  std::vector<ReportImage> images;   ///< written plots, paths relative to the run folder
  std::vector<std::string> notes;    ///< why some were not drawn
};

/// Draws every figure whose columns the run has. Never throws for a missing or failing gnuplot
/// (the notes say so); throws InputError only for a run folder without its time series. Stops before
/// the next figure once `interrupt` (may be null) is set.
RunPlotsResult drawRunPlots(const std::string& runFolder, const RunPlotMarks& marks,
                            const Plotter& plotter = Plotter(), const std::atomic<bool>* interrupt = nullptr);

}  // namespace ridersim::report

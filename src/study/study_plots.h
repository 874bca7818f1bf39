#pragma once
// A study's plots, drawn by gnuplot into plots/ (report/plot.h): a curated few, not every column
// against every other. Each headline figure the runs vary in (study_plots.cpp, kHeadlineFigures: the
// trigger, the force, the pitch, the stop, the motors, the tyres, the detectors' peaks, the joints)
// against each numeric varied key, and a map of the outcomes over the first two keys; every point
// coloured by its run's outcome and, in a population of both sexes, shaded by sex. Left out: a
// figure that is the same in every run, one that is a function of the key it would be drawn against
// (the driver's mass against the subject's), and the key against itself.
//
// The detector curves read as a population: for each panic detector, the share of the runs
// (riders) whose peak reaches a threshold, against the threshold (study/detector_curves.h), one
// staircase per group (the crouch of a grid of crouches, and the sex when the population has both),
// with the scenario's threshold marked.

#include <string>
#include <vector>

#include "report/html_report.h"
#include "study/run_outcome.h"
#include "study/run_record.h"
#include "study/study_plan.h"
#include "study/sweep_table.h"

namespace ridersim::study {

/// A column as an axis label with its unit: "subject.mass_kg" -> "subject mass [kg]",
/// "max_abs_wheel_slip_m_per_s" -> "largest |wheel slip| [m/s]" (the headline figures have labels of
/// their own; any other column is its words and the unit its name ends in).
std::string axisLabel(const std::string& column);

/// The headline figure columns of `table` that its plots and its runs table show, in their order.
std::vector<std::string> headlineColumns(const SweepTable& table);

/// The scatter plots and the outcome map; `outcomes` by row of `table` (row 0, the header, excluded).
/// Returns the images for the page; gnuplot's trouble goes to `notes` (once).
std::vector<report::ReportImage> drawStudyPlots(const StudyPlan& plan, const SweepTable& table,
                                                const std::vector<RunOutcome>& outcomes, const std::string& folder,
                                                std::vector<std::string>& notes);

/// The detector curves (plots/detector-<name>.csv and .png); `records` gives the scenario's thresholds.
std::vector<report::ReportImage> drawDetectorCurves(const StudyPlan& plan, const SweepTable& table,
                                                    const std::vector<RunRecord>& records, const std::string& folder,
                                                    std::vector<std::string>& notes);

}  // namespace ridersim::study

#pragma once
// A study's pass/fail table: when its runs carry a type-approval verdict (summary.json `homologation`,
// sim/homologation_monitor.h), one row per combination of the varied columns but one, and one column
// per value of that one: the rider's mass when it varies (a track's elements against the riders),
// else the last varied column. A cell is `pass`, or the limits the run did not meet, or the run's
// status when it has no verdict (it did not run).

#include <optional>
#include <vector>

#include "report/html_report.h"
#include "study/run_record.h"
#include "study/study_plan.h"

namespace ridersim::study {

/// Empty when no run has a verdict.
std::optional<report::ReportTable> passFailTable(const StudyPlan& plan, const std::vector<RunRecord>& records);

}  // namespace ridersim::study

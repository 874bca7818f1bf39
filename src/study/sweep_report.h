#pragma once
// The outputs of a study, written once all its runs are done: sweep.csv (one row per run, in plan
// order), sweep.json (the study, versions, totals), plots/ (each metric against each numeric varied
// key, and a map of the outcomes over the first two) and report.html.

#include <string>
#include <vector>

#include "study/run_record.h"
#include "study/study_plan.h"

namespace ridersim::study {

/// What a run's row says about it, for the plots' colours and the map: failed (no result: bad input,
/// integrator failure, crash), fell, triggered (the safety detector fired) or not triggered. In the
/// order of the plots' legends.
enum class RunOutcome { Triggered, NotTriggered, Fell, Failed };

}  // namespace ridersim::study

namespace ridersim {

template <>
struct EnumNames<study::RunOutcome> {
  static constexpr std::array<std::pair<study::RunOutcome, std::string_view>, 4> table{{
      {study::RunOutcome::Triggered, "triggered"},
      {study::RunOutcome::NotTriggered, "not_triggered"},
      {study::RunOutcome::Fell, "fell"},
      {study::RunOutcome::Failed, "failed"},
  }};
};

}  // namespace ridersim

namespace ridersim::study {

/// How the study ran (for sweep.json; none of it enters sweep.csv but the runs' wall times).
struct SweepExecution {
  std::string where;         ///< "local" or "mpi"
  int workers = 1;           ///< local jobs, or MPI ranks computing runs
  double wallTime = 0;       ///< [s] this invocation, from the plan to the last result
  int resumed = 0;           ///< runs whose results an earlier invocation had saved
};

/// The outcome of a run, from its record.
RunOutcome outcomeOf(const RunRecord& record);

/// The header and rows of sweep.csv, as text cells.
std::vector<std::string> sweepColumns(const StudyPlan& plan);
std::vector<std::string> sweepRow(const PlannedRun& run, const RunRecord& record);

/// Writes every output into `folder`. `records` holds one record per run of the plan, by index.
void writeSweep(const StudyPlan& plan, const std::vector<RunRecord>& records, const SweepExecution& execution,
                const std::string& folder);

}  // namespace ridersim::study

#pragma once
// What a run of a study came to, in the words of its verdict (report/run_verdict.h): the categories
// a study counts on its report's first line and on the terminal's last ("187 triggered, 13 missed,
// 0 fell, 0 failed"), and that its plots colour.
//
// Whether a run without a trigger is a miss or a plain completed run, and a trigger a catch or a
// false alarm, is not in the run: it is what the study asks of its runs (`expect_trigger:` in the
// study file, study/study_spec.h). A study that says nothing counts triggered and not triggered.

#include <optional>
#include <string>
#include <vector>

#include "core/named_enum.h"
#include "study/run_record.h"

namespace ridersim::study {

/// In the order of the counts and of the plots' legends.
enum class RunOutcome {
  Triggered,     ///< the safety detector fired (on a panic move, when the study expects one)
  Missed,        ///< it did not, in a study whose runs hold a panic move it must catch
  FalseAlarm,    ///< it fired, in a study whose runs hold none
  NotTriggered,  ///< it did not, in a study that says nothing of what to expect
  Complete,      ///< ran to its end: the detector off, or not firing where nothing was to be caught
  Fell,          ///< the vehicle fell: a finding, not an error
  Failed,        ///< the simulation failed (diverged, integrator failure, crash, unexpected error)
  BadInput,      ///< the scenario or the model refused the run's values
};

}  // namespace ridersim::study

namespace ridersim {

template <>
struct EnumNames<study::RunOutcome> {
  static constexpr std::array<std::pair<study::RunOutcome, std::string_view>, 8> table{{
      {study::RunOutcome::Triggered, "triggered"},
      {study::RunOutcome::Missed, "missed"},
      {study::RunOutcome::FalseAlarm, "false_alarm"},
      {study::RunOutcome::NotTriggered, "not_triggered"},
      {study::RunOutcome::Complete, "complete"},
      {study::RunOutcome::Fell, "fell"},
      {study::RunOutcome::Failed, "failed"},
      {study::RunOutcome::BadInput, "bad_input"},
  }};
};

}  // namespace ridersim

namespace ridersim::study {

/// The outcome of a run, from its record; `expectTrigger` as the study's (empty: it says nothing).
RunOutcome outcomeOf(const RunRecord& record, std::optional<bool> expectTrigger);

/// An outcome as people read it: "false alarm", "not triggered".
std::string outcomeWords(RunOutcome outcome);

/// How many runs had each outcome, in RunOutcome order.
std::vector<std::pair<RunOutcome, int>> outcomeCounts(const std::vector<RunOutcome>& outcomes);

/// The counts in one line: every outcome that occurred, and fell and failed always (a reader looks
/// for those two), e.g. "187 triggered, 13 missed, 0 fell, 0 failed".
std::string countsLine(const std::vector<std::pair<RunOutcome, int>>& counts);

}  // namespace ridersim::study

#include "study/run_outcome.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/field_columns.h"
#include "sim/run_results.h"

namespace ridersim::study {

namespace {

/// The summary's flag at the declared field's place (sim/run_results.h), false where it has none.
bool flagAt(const nlohmann::json& summary, const nlohmann::json::json_pointer& at) {
  return summary.contains(at) && summary.at(at).is_boolean() && summary.at(at).get<bool>();
}

}  // namespace

RunOutcome outcomeOf(const RunRecord& r, std::optional<bool> expectTrigger) {
  if (r.failure == RunFailure::BadInput) return RunOutcome::BadInput;
  if (r.ended(sim::RunStatus::Fell)) return RunOutcome::Fell;
  if (!r.ended(sim::RunStatus::Complete) || !r.summary.is_object()) return RunOutcome::Failed;
  static const sim::RunResults declared;
  static const nlohmann::json::json_pointer enabled = fields::pointerTo(declared, declared.safety.enabled);
  static const nlohmann::json::json_pointer triggered = fields::pointerTo(declared, declared.safety.triggered);
  if (!flagAt(r.summary, enabled)) return RunOutcome::Complete;  // nothing could fire
  if (flagAt(r.summary, triggered))
    return expectTrigger == false ? RunOutcome::FalseAlarm : RunOutcome::Triggered;
  if (!expectTrigger) return RunOutcome::NotTriggered;
  return *expectTrigger ? RunOutcome::Missed : RunOutcome::Complete;
}

std::string outcomeWords(RunOutcome outcome) {
  std::string words(nameOf(outcome));
  std::replace(words.begin(), words.end(), '_', ' ');
  return words;
}

std::vector<std::pair<RunOutcome, int>> outcomeCounts(const std::vector<RunOutcome>& outcomes) {
  std::vector<std::pair<RunOutcome, int>> counts;
  for (const auto& [outcome, name] : EnumNames<RunOutcome>::table)
    counts.emplace_back(outcome, static_cast<int>(std::count(outcomes.begin(), outcomes.end(), outcome)));
  return counts;
}

std::string countsLine(const std::vector<std::pair<RunOutcome, int>>& counts) {
  std::string line;
  for (const auto& [outcome, n] : counts)
    if (n > 0 || outcome == RunOutcome::Fell || outcome == RunOutcome::Failed)
      line += fmt::format("{}{} {}", line.empty() ? "" : ", ", n, outcomeWords(outcome));
  return line;
}

}  // namespace ridersim::study

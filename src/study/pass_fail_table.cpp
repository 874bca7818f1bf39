#include "study/pass_fail_table.h"

#include <algorithm>
#include <map>

namespace ridersim::study {

namespace {

/// Whether one of the panic-crouch detectors (the platform force's absolute, relative or rate
/// detector) braked the run. Said beside the verdict, which the annex does not make depend on it: on
/// a track whose rider stands still such braking is a false alarm at an obstacle.
bool crouchDetectorBraked(const nlohmann::json& summary) {
  const nlohmann::json::json_pointer event("/safety/trigger_event"), braking("/safety/braking_start_time_s");
  if (!summary.contains(event) || !summary.at(event).is_string() || !summary.contains(braking)) return false;
  return summary.at(event).get<std::string>().rfind("safety_trigger_platform_force", 0) == 0;
}

/// The verdict of one run as a cell.
std::string verdictCell(const RunRecord& r) {
  if (!r.summary.is_object() || !r.summary.contains("homologation")) return r.statusName();
  const nlohmann::json& h = r.summary.at("homologation");
  std::string cell;
  if (h.at("passed").get<bool>()) cell = "pass";
  for (const nlohmann::json& failure : h.at("failures")) cell += (cell.empty() ? "" : ", ") + failure.get<std::string>();
  if (crouchDetectorBraked(r.summary)) cell += "; the crouch detector braked";
  return cell;
}

/// The varied column the table spreads across.
std::size_t spreadColumn(const StudyPlan& plan) {
  const auto mass = std::find(plan.variedColumns.begin(), plan.variedColumns.end(), "subject.mass_kg");
  return mass != plan.variedColumns.end() ? static_cast<std::size_t>(mass - plan.variedColumns.begin())
                                          : plan.variedColumns.size() - 1;
}

}  // namespace

std::optional<report::ReportTable> passFailTable(const StudyPlan& plan, const std::vector<RunRecord>& records) {
  const bool judged = std::any_of(records.begin(), records.end(), [](const RunRecord& r) {
    return r.summary.is_object() && r.summary.contains("homologation");
  });
  if (!judged || plan.variedColumns.empty()) return std::nullopt;
  const std::size_t spread = spreadColumn(plan);
  report::ReportTable t;
  t.title = "Type-approval verdict per " + plan.variedColumns[spread];
  for (std::size_t c = 0; c < plan.variedColumns.size(); ++c)
    if (c != spread) t.header.push_back(plan.variedColumns[c]);
  std::map<std::string, std::size_t> columnOf;  // a spread value's column
  std::map<std::vector<std::string>, std::size_t> rowOf;  // the other values' row
  for (const PlannedRun& run : plan.runs) {
    const std::string& value = run.varied[spread].value;
    if (!columnOf.count(value)) {
      columnOf[value] = t.header.size();
      t.header.push_back(plan.variedColumns[spread] + " = " + value);
    }
  }
  for (const PlannedRun& run : plan.runs) {  // rows in the plan's order: the cases first, as the study lists them
    std::vector<std::string> key;
    for (std::size_t c = 0; c < run.varied.size(); ++c)
      if (c != spread) key.push_back(run.varied[c].value);
    if (!rowOf.count(key)) {
      rowOf[key] = t.rows.size();
      std::vector<std::string> row = key;
      row.resize(t.header.size());
      t.rows.push_back(row);
    }
    t.rows[rowOf[key]][columnOf[run.varied[spread].value]] = verdictCell(records.at(run.index));
  }
  return t;
}

}  // namespace ridersim::study

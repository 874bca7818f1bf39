#include "study/run_row.h"

#include <algorithm>

#include "report/csv_writer.h"
#include "sim/run_results.h"

namespace ridersim::study {

namespace {

/// The columns of a run's results, from their declarations.
const std::vector<fields::Column>& resultColumns() {
  static const std::vector<fields::Column> columns = fields::columnsOf(sim::RunResults{});
  return columns;
}

/// A number as table text, a text as itself; anything else (absent, null) is an empty cell.
std::string cellAt(const nlohmann::json& summary, const nlohmann::json::json_pointer& at) {
  if (!summary.is_object() || !summary.contains(at)) return {};
  const nlohmann::json& value = summary.at(at);
  if (value.is_number()) return report::formatNumber(value.get<double>());
  if (value.is_string()) return value.get<std::string>();
  return {};
}

}  // namespace

std::vector<std::string> cellsOf(const std::vector<fields::Column>& columns, const nlohmann::json& summary) {
  std::vector<std::string> cells;
  for (const fields::Column& c : columns) cells.push_back(cellAt(summary, c.at));
  return cells;
}

const std::vector<std::string>& metricColumns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c{"status", "message"};
    for (const fields::Column& m : resultColumns()) c.push_back(m.name);
    c.push_back("wall_time_s");
    return c;
  }();
  return columns;
}

std::vector<ColumnMeaning> metricColumnMeanings() {
  std::vector<ColumnMeaning> out{{"status", "status", "how the run ended (complete, fell, diverged, …) or why it has no "
                                                     "result (bad_input, error, crashed)"},
                                 {"message", "message", "why, for a run that did not complete"}};
  for (const fields::Column& c : resultColumns()) {
    std::string dotted = c.at.to_string();
    std::replace(dotted.begin(), dotted.end(), '/', '.');
    out.push_back({c.name, dotted.substr(1), c.meaning});
  }
  out.push_back({"wall_time_s", "", "[s] the run's time in its worker, from loading the scenario to the summary"});
  return out;
}

std::vector<std::string> metricValues(const std::string& status, const std::string& message,
                                      const nlohmann::json& summary, double wallTime) {
  std::vector<std::string> values{status, message};
  const std::vector<std::string> cells = cellsOf(resultColumns(), summary);
  values.insert(values.end(), cells.begin(), cells.end());
  values.push_back(report::formatNumber(wallTime));
  return values;
}

}  // namespace ridersim::study

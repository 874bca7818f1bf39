#pragma once
// The row of sweep.csv a run gives: its outcome and the figures a study compares, read from the run's
// summary (sim/run_summary.h), so that a study's row and the row of `ridersim run`'s summary.json with
// the same overrides are the same by construction. The figures are the run's result fields marked as
// columns (sim/run_results.h, core/field_columns.h): a field marked there is a column here.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/field_columns.h"

namespace ridersim::study {

/// The metric columns, after the varied ones, with their units; "wall_time_s" is the last.
const std::vector<std::string>& metricColumns();

/// What a metric column holds, for its reference page (scenarios/studies/COLUMNS.md).
struct ColumnMeaning {
  std::string name;
  std::string source;   ///< where in the run's summary.json, as a dotted key; empty: the study's own
  std::string meaning;
};

/// metricColumns() with their meanings, from the result declarations.
std::vector<ColumnMeaning> metricColumnMeanings();

/// The run's values in metricColumns() order, as table text: numbers with the run tables' 9
/// significant digits, empty where a run has no such figure (no trigger, no braking, a failed start).
/// `status` and `message` come from the caller: a run that could not start has no summary.
std::vector<std::string> metricValues(const std::string& status, const std::string& message,
                                      const nlohmann::json& summary, double wallTime);

/// The cells of `columns` in a written result `summary` (empty where it has no value), for any result
/// struct's columns (fields::columnsOf).
std::vector<std::string> cellsOf(const std::vector<fields::Column>& columns, const nlohmann::json& summary);

}  // namespace ridersim::study

#include "study/sweep_report.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include <fmt/format.h>

#include "core/field_columns.h"
#include "core/simbody.h"
#include "report/csv_writer.h"
#include "report/html_report.h"
#include "report/output_file.h"
#include "report/plot.h"
#include "sim/run_results.h"
#include "study/detector_curves.h"
#include "study/pass_fail_table.h"
#include "study/run_row.h"
#include "study/sweep_table.h"

namespace ridersim::study {

namespace {

/// The outcomes, in the order of the plots' legends (their codes in the plot data), with their colours.
struct Outcome {
  RunOutcome outcome;
  const char* color;
  std::string name() const { return std::string(nameOf(outcome)); }
};
constexpr Outcome kOutcomes[] = {{RunOutcome::Triggered, "#1b9e77"}, {RunOutcome::NotTriggered, "#d95f02"},
                                 {RunOutcome::Fell, "#e7298a"}, {RunOutcome::Failed, "#7f7f7f"}};

std::string csvCell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csvLine(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + csvCell(cells[i]);
  return line + "\n";
}

/// The table as text cells, header first.
std::vector<std::vector<std::string>> sweepTable(const StudyPlan& plan, const std::vector<RunRecord>& records) {
  std::vector<std::vector<std::string>> table{sweepColumns(plan)};
  for (const PlannedRun& run : plan.runs) table.push_back(sweepRow(run, records.at(run.index)));
  return table;
}

/// Columns whose every cell is a number (or empty) and at least one is: what can be plotted.
std::vector<int> numericColumns(const std::vector<std::vector<std::string>>& table) {
  std::vector<int> columns;
  for (std::size_t c = 0; c < table.front().size(); ++c) {
    bool any = false, all = true;
    for (std::size_t r = 1; r < table.size(); ++r) {
      any = any || isNumeric(table[r][c]);
      all = all && (table[r][c].empty() || isNumeric(table[r][c]));
    }
    if (any && all && table.front()[c] != "wall_time_s") columns.push_back(static_cast<int>(c));
  }
  return columns;
}

/// plots/sweep-numeric.csv: the numeric columns and the outcome as a code (its index in kOutcomes),
/// which is what gnuplot draws from (sweep.csv's quoted messages are not for gnuplot).
std::string writePlotData(const std::vector<std::vector<std::string>>& table, const std::vector<int>& columns,
                          const std::string& path) {
  const auto outcomeColumn = static_cast<std::size_t>(
      std::find(table.front().begin(), table.front().end(), "outcome") - table.front().begin());
  std::string text;
  for (std::size_t r = 0; r < table.size(); ++r) {
    std::vector<std::string> cells;
    for (int c : columns) cells.push_back(r == 0 || !table[r][c].empty() ? table[r][c] : "NaN");
    if (r == 0) cells.push_back("outcome_code");
    else
      for (std::size_t k = 0; k < std::size(kOutcomes); ++k)
        if (table[r][outcomeColumn] == kOutcomes[k].name()) cells.push_back(std::to_string(k));
    text += csvLine(cells);
  }
  report::writeFileAtomically(path, text);
  return path;
}

std::set<std::string> distinctValues(const std::vector<std::vector<std::string>>& table, int column) {
  std::set<std::string> values;
  for (std::size_t r = 1; r < table.size(); ++r) values.insert(table[r][column]);
  return values;
}

/// `y` against `x`, one colour per outcome present.
report::PlotSpec scatter(const std::string& x, const std::string& y, const std::set<std::string>& outcomes,
                         const std::string& title) {
  report::PlotSpec spec;
  spec.title = title;
  spec.xColumn = x;
  spec.xLabel = x;
  spec.yLabel = y;
  for (std::size_t k = 0; k < std::size(kOutcomes); ++k)
    if (outcomes.count(kOutcomes[k].name())) {
      report::PlotSeries s;
      s.column = y;
      s.label = kOutcomes[k].name();
      s.color = kOutcomes[k].color;
      s.points = true;
      s.whereColumn = "outcome_code";
      s.whereValue = static_cast<double>(k);
      spec.series.push_back(s);
    }
  spec.width = 900;
  spec.height = 560;
  return spec;
}

/// The plots; returns them for the report, and what went wrong with gnuplot as notes.
std::vector<report::ReportImage> drawPlots(const StudyPlan& plan, const std::vector<std::vector<std::string>>& table,
                                           const std::string& folder, std::vector<std::string>& notes) {
  const std::vector<int> numeric = numericColumns(table);
  if (numeric.empty()) return {};
  const std::string plots = folder + "/plots";
  std::filesystem::create_directories(plots);
  const std::string data = writePlotData(table, numeric, plots + "/sweep-numeric.csv");
  const std::vector<std::string>& header = table.front();
  std::set<std::string> outcomes;
  const int outcomeColumn = static_cast<int>(std::find(header.begin(), header.end(), "outcome") - header.begin());
  outcomes = distinctValues(table, outcomeColumn);
  std::vector<std::string> keys, metrics;
  for (int c : numeric) {
    const bool varied = std::count(plan.variedColumns.begin(), plan.variedColumns.end(), header[c]) > 0;
    if (varied && distinctValues(table, c).size() > 1) keys.push_back(header[c]);
    if (!varied && distinctValues(table, c).size() > 1) metrics.push_back(header[c]);  // a constant says nothing
  }
  std::vector<report::ReportImage> images;
  const report::Plotter plotter;
  auto draw = [&](const report::PlotSpec& spec, const std::string& name, const std::string& caption) {
    const report::PlotResult r = plotter.plot(spec, data, plots + "/" + name);
    if (r.written()) images.push_back({"plots/" + name, caption});
    else if (notes.empty() || notes.back() != r.message) notes.push_back(r.message);
    return r.written();
  };
  if (keys.size() >= 2)
    draw(scatter(keys[0], keys[1], outcomes, fmt::format("outcomes over {} and {}", keys[0], keys[1])),
         "map.png", fmt::format("outcome of each run over {} × {}", keys[0], keys[1]));
  for (const std::string& key : keys)
    for (const std::string& metric : metrics)
      if (!draw(scatter(key, metric, outcomes, fmt::format("{} against {}", metric, key)),
                fmt::format("{}-vs-{}.png", metric, key), fmt::format("{} against {}", metric, key)))
        return images;  // gnuplot missing or failing: once is enough
  return images;
}

/// The column the detector curves are grouped by: the first grid key, else the first varied column, of
/// text (the crouch's motion file, the sex) with 2 to 8 values; empty: one group.
std::string curveGroupColumn(const StudyPlan& plan, const std::vector<std::vector<std::string>>& table) {
  const std::vector<std::string>& header = table.front();
  std::vector<std::string> candidates;
  for (const GridAxis& axis : plan.spec.grid) candidates.push_back(axis.key);
  candidates.insert(candidates.end(), plan.variedColumns.begin(), plan.variedColumns.end());
  for (const std::string& name : candidates) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) continue;
    const int c = static_cast<int>(it - header.begin());
    const std::set<std::string> values = distinctValues(table, c);
    const bool text = std::none_of(values.begin(), values.end(), isNumeric);
    if (text && values.size() >= 2 && values.size() <= 8) return name;
  }
  return {};
}

/// A group's name in a legend: a file's name without its folders.
std::string legendOf(const std::string& group) {
  return std::filesystem::path(group).filename().string();
}

/// Each panic detector's fire-rate curve against its threshold (study/detector_curves.h), one line per
/// group: plots/detector-<name>.csv and .png.
std::vector<report::ReportImage> drawDetectorCurves(const StudyPlan& plan, const std::vector<std::vector<std::string>>& table,
                                                    const std::string& folder, std::vector<std::string>& notes) {
  std::vector<report::ReportImage> images;
  const std::string group = curveGroupColumn(plan, table);
  const report::Plotter plotter;
  std::filesystem::create_directories(folder + "/plots");
  for (const DetectorCurves& d : detectorCurves(table, group)) {
    const std::string stem = "plots/detector-" + d.detector;
    std::string text = csvLine({"threshold", "share_firing", "group_code"});
    report::PlotSpec spec;
    spec.title = fmt::format("{} detector: share of runs that would fire, against its threshold", d.detector);
    spec.xColumn = "threshold";
    spec.xLabel = "threshold (" + d.unit + ")";
    spec.yLabel = "share of runs firing";
    for (std::size_t g = 0; g < d.curves.size(); ++g) {
      for (const auto& [x, share] : d.curves[g].points)
        text += csvLine({report::formatNumber(x), report::formatNumber(share), std::to_string(g)});
      report::PlotSeries line;
      line.column = "share_firing";
      line.label = fmt::format("{} ({} runs)", legendOf(d.curves[g].group), d.curves[g].runs);
      line.whereColumn = "group_code";
      line.whereValue = static_cast<double>(g);
      spec.series.push_back(line);
    }
    report::writeFileAtomically(folder + "/" + stem + ".csv", text);
    const report::PlotResult r = plotter.plot(spec, folder + "/" + stem + ".csv", folder + "/" + stem + ".png");
    if (!r.written()) {
      if (notes.empty() || notes.back() != r.message) notes.push_back(r.message);
      return images;  // gnuplot missing or failing: once is enough
    }
    images.push_back({stem + ".png", fmt::format("{} detector: the share of runs (per {}) in which it fires at each "
                                                 "threshold; a normal-riding study's curve is its false-alarm rate, "
                                                 "a panic study's its detection rate",
                                                 d.detector, group.empty() ? "study" : group)});
  }
  return images;
}

std::string simbodyVersion() {
  int major = 0, minor = 0, build = 0;
  SimTK_version_simbody(&major, &minor, &build);
  return fmt::format("{}.{}.{}", major, minor, build);
}

nlohmann::json totals(const StudyPlan& plan, const std::vector<RunRecord>& records, const SweepExecution& e) {
  std::map<std::string, int> statuses, outcomes;
  double runsWall = 0;
  for (const RunRecord& r : records) {
    ++statuses[r.statusName()];
    ++outcomes[std::string(nameOf(outcomeOf(r)))];
    runsWall += r.wallTime;
  }
  const double capacity = e.wallTime * e.workers;
  return {{"study", plan.spec.name},
          {"description", plan.spec.description},
          {"study_file", plan.spec.sourceFile},
          {"scenario_file", plan.spec.scenarioFile},
          {"scenario_fingerprint", plan.scenarioFingerprint},
          {"varied", plan.variedColumns},
          {"versions", {{"ridersim", RIDERSIM_VERSION}, {"simbody", simbodyVersion()}}},
          {"runs", records.size()},
          {"statuses", statuses},
          {"outcomes", outcomes},
          {"execution",
           {{"where", e.where},
            {"workers", e.workers},
            {"wall_time_s", e.wallTime},
            {"runs_resumed", e.resumed},
            {"sum_of_run_wall_times_s", runsWall},
            // Of the workers' time in this invocation, the share not spent inside runs: process start,
            // hand-over, waiting for the slowest run at the end (resumed runs excluded).
            {"overhead_fraction_of_worker_time", e.resumed == 0 && capacity > 0 ? 1.0 - runsWall / capacity : 0.0}}}};
}

}  // namespace

RunOutcome outcomeOf(const RunRecord& r) {
  if (r.ended(sim::RunStatus::Fell)) return RunOutcome::Fell;
  if (!r.ended(sim::RunStatus::Complete) || !r.summary.is_object()) return RunOutcome::Failed;
  static const sim::RunResults declared;
  static const nlohmann::json::json_pointer triggered = fields::pointerTo(declared, declared.safety.triggered);
  return r.summary.contains(triggered) && r.summary.at(triggered).get<bool>() ? RunOutcome::Triggered
                                                                               : RunOutcome::NotTriggered;
}

std::vector<std::string> sweepColumns(const StudyPlan& plan) {
  std::vector<std::string> c{"run"};
  c.insert(c.end(), plan.variedColumns.begin(), plan.variedColumns.end());
  c.push_back("outcome");
  c.insert(c.end(), metricColumns().begin(), metricColumns().end());
  return c;
}

std::vector<std::string> sweepRow(const PlannedRun& run, const RunRecord& record) {
  std::vector<std::string> row{run.id};
  for (const VariedValue& v : run.varied) row.push_back(v.value);
  row.push_back(std::string(nameOf(outcomeOf(record))));
  const std::vector<std::string> metrics =
      metricValues(record.statusName(), record.message, record.summary, record.wallTime);
  row.insert(row.end(), metrics.begin(), metrics.end());
  return row;
}

void writeSweep(const StudyPlan& plan, const std::vector<RunRecord>& records, const SweepExecution& execution,
                const std::string& folder) {
  const std::vector<std::vector<std::string>> table = sweepTable(plan, records);
  std::string csv;
  for (const std::vector<std::string>& row : table) csv += csvLine(row);
  report::writeFileAtomically(folder + "/sweep.csv", csv);
  nlohmann::json summary = totals(plan, records, execution);
  report::HtmlReport page;
  page.title = "ridersim study: " + plan.spec.name;
  page.plots = drawPlots(plan, table, folder, page.notes);
  for (report::ReportImage& image : drawDetectorCurves(plan, table, folder, page.notes)) page.plots.push_back(image);
  page.notes.push_back(fmt::format("sweep.csv: one row per run ({} runs); results/: each run's summary", records.size()));
  page.summary = summary;
  std::vector<std::string> outputs{"sweep.csv", "report.html", "plots/", "results/"};
  if (std::optional<report::ReportTable> verdicts = passFailTable(plan, records)) {
    std::string text = csvLine(verdicts->header);
    for (const std::vector<std::string>& row : verdicts->rows) text += csvLine(row);
    report::writeFileAtomically(folder + "/pass_fail.csv", text);
    outputs.insert(outputs.begin() + 1, "pass_fail.csv");
    page.tables.push_back(std::move(*verdicts));
  }
  report::writeHtmlReport(page, folder);
  summary["outputs"] = outputs;
  report::writeFileAtomically(folder + "/sweep.json", summary.dump(2) + "\n");  // last: the study is complete
}

}  // namespace ridersim::study

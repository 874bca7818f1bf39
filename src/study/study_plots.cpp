#include "study/study_plots.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "report/csv_writer.h"
#include "report/output_file.h"
#include "report/plot.h"
#include "study/detector_curves.h"

namespace ridersim::study {

namespace {

/// A headline figure: its column and its axis label, with the unit.
struct Figure {
  const char* column;
  const char* label;
};

/// In the order a reader asks about a run: was the crouch caught, how hard it was, how the vehicle
/// braked and stopped; what the push or the obstacle did (empty in a study without them, so they come
/// before the figures every run has); what the motors and tyres gave, what each detector saw, what the
/// joints bore.
constexpr Figure kHeadlineFigures[] = {
    {"trigger_time_s", "safety trigger time [s]"},
    {"peak_platform_force_rise_N", "peak platform-force rise [N]"},
    {"max_abs_pitch_while_braking_deg", "largest pitch while braking [deg]"},
    {"stopping_distance_m", "stopping distance after the trigger [m]"},
    {"disturbance_peak_pitch_change_deg", "pitch change after the push [deg]"},
    {"disturbance_travel_m", "travel after the push [m]"},
    {"obstacle_peak_wheel_load_N", "peak wheel load at the obstacle [N]"},
    {"homologation_max_slip_m_per_s", "largest wheel slip on the track [m/s]"},
    {"max_abs_pitch_deg", "largest chassis pitch [deg]"},
    {"max_abs_motor_torque_Nm", "largest motor torque [N·m]"},
    {"min_tire_load_N", "least tyre load [N]"},
    {"max_friction_use", "largest friction use [share of grip]"},
    {"max_abs_wheel_slip_m_per_s", "largest wheel slip [m/s]"},
    {"absolute_peak_N", "absolute detector: peak force rise [N]"},
    {"relative_peak_share_of_standing", "relative detector: peak rise [share of standing force]"},
    {"rate_peak_N_per_s", "rate detector: peak force rate [N/s]"},
    {"max_knee_moment_Nm", "largest knee moment [N·m]"},
    {"max_hip_moment_Nm", "largest hip moment [N·m]"},
};

/// More plots than this per key bury the few that matter.
constexpr std::size_t kMaxFiguresPerKey = 8;

/// A column name's unit suffix and how an axis shows it, longest first.
constexpr std::pair<const char*, const char*> kUnits[] = {
    {"_m_per_s2", "m/s²"}, {"_m_per_s", "m/s"}, {"_N_per_s", "N/s"}, {"_share_of_standing", "share of standing"},
    {"_Nm", "N·m"},        {"_deg", "deg"},     {"_kg", "kg"},       {"_bw", "body weights"},
    {"_N", "N"},           {"_m", "m"},         {"_s", "s"},
};

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// The unit a column's name ends in, as an axis shows it; empty: none known.
std::string unitShown(const std::string& column) {
  for (const auto& [suffix, shown] : kUnits)
    if (endsWith(column, suffix)) return shown;
  return "";
}

/// The colours of an outcome (ColorBrewer "Paired": a dark and a light shade of one hue): women the
/// dark, men the light; a population of one sex or none, the dark.
struct OutcomeColours {
  RunOutcome outcome;
  const char* dark;
  const char* light;
};
constexpr OutcomeColours kColours[] = {
    {RunOutcome::Triggered, "#33a02c", "#b2df8a"},   {RunOutcome::Missed, "#ff7f00", "#fdbf6f"},
    {RunOutcome::FalseAlarm, "#6a3d9a", "#cab2d6"},  {RunOutcome::NotTriggered, "#ff7f00", "#fdbf6f"},
    {RunOutcome::Complete, "#1f78b4", "#a6cee3"},    {RunOutcome::Fell, "#e31a1c", "#fb9a99"},
    {RunOutcome::Failed, "#636363", "#bdbdbd"},      {RunOutcome::BadInput, "#252525", "#969696"},
};

const OutcomeColours& coloursOf(RunOutcome o) {
  return *std::find_if(std::begin(kColours), std::end(kColours), [&](const OutcomeColours& c) { return c.outcome == o; });
}

/// The sexes of the rows ("" for none), when the study varies the sex.
std::vector<std::string> sexesOf(const SweepTable& table) {
  const int sex = columnOf(table.front(), "subject.sex");
  std::vector<std::string> out;
  for (std::size_t r = 1; r < table.size(); ++r) out.push_back(sex >= 0 ? table[r][sex] : "");
  return out;
}

/// A point group of the scatter plots: an outcome, and a sex when the population has both.
struct PointGroup {
  RunOutcome outcome;
  std::string sex;
  int runs = 0;
};

std::vector<PointGroup> pointGroups(const std::vector<RunOutcome>& outcomes, const std::vector<std::string>& sexes) {
  std::vector<PointGroup> groups;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&](const PointGroup& g) { return g.outcome == outcomes[i] && g.sex == sexes[i]; });
    if (it == groups.end()) groups.push_back({outcomes[i], sexes[i], 1});
    else ++it->runs;
  }
  std::sort(groups.begin(), groups.end(), [](const PointGroup& a, const PointGroup& b) {
    return std::pair(static_cast<int>(a.outcome), a.sex) < std::pair(static_cast<int>(b.outcome), b.sex);
  });
  return groups;
}

/// plots/study-points.csv: the numeric columns and each row's point group (its index in `groups`).
std::string writePointData(const SweepTable& table, const std::vector<int>& columns, const std::vector<PointGroup>& groups,
                           const std::vector<RunOutcome>& outcomes, const std::vector<std::string>& sexes,
                           const std::string& path) {
  std::string text;
  for (int c : columns) text += table.front()[c] + ",";
  text += "point_group\n";
  for (std::size_t r = 1; r < table.size(); ++r) {
    for (int c : columns) text += (table[r][c].empty() ? "NaN" : table[r][c]) + ",";
    const auto g = std::find_if(groups.begin(), groups.end(), [&](const PointGroup& p) {
      return p.outcome == outcomes[r - 1] && p.sex == sexes[r - 1];
    });
    text += std::to_string(g - groups.begin()) + "\n";
  }
  report::writeFileAtomically(path, text);
  return path;
}

/// The values of column `c` in the rows, NaN where empty.
std::vector<double> valuesOf(const SweepTable& table, int c) {
  std::vector<double> out;
  for (std::size_t r = 1; r < table.size(); ++r) {
    double v = NAN;
    numberIn(table[r][c], v);
    out.push_back(v);
  }
  return out;
}

std::size_t distinctCount(const std::vector<double>& values) {
  std::set<double> distinct;
  for (double v : values)
    if (std::isfinite(v)) distinct.insert(v);
  return distinct.size();
}

/// `y` lies on a straight line through `x` over the rows: a column derived from the key (the driver's
/// mass from the subject's) rather than a result of the run. Judged only with enough distinct x values
/// for a line to mean something.
bool derivedFrom(const std::vector<double>& y, const std::vector<double>& x) {
  std::set<double> xs;
  double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
    xs.insert(x[i]);
    n += 1, sx += x[i], sy += y[i], sxx += x[i] * x[i], syy += y[i] * y[i], sxy += x[i] * y[i];
  }
  if (xs.size() < 4) return false;
  const double cov = n * sxy - sx * sy, vx = n * sxx - sx * sx, vy = n * syy - sy * sy;
  return vx > 0 && vy > 0 && cov * cov >= (1 - 1e-9) * vx * vy;
}

/// `y` against `x`, one series per point group.
report::PlotSpec scatter(const std::string& x, const std::string& y, const std::vector<PointGroup>& groups,
                         const std::string& title) {
  report::PlotSpec spec;
  spec.title = title;
  spec.xColumn = x;
  spec.xLabel = axisLabel(x);
  spec.yLabel = axisLabel(y);
  const bool bothSexes = std::any_of(groups.begin(), groups.end(), [&](const PointGroup& g) { return g.sex != groups.front().sex; });
  for (std::size_t k = 0; k < groups.size(); ++k) {
    report::PlotSeries s;
    s.column = y;
    s.label = fmt::format("{}{} ({})", outcomeWords(groups[k].outcome), bothSexes ? ", " + groups[k].sex : "", groups[k].runs);
    s.color = bothSexes && groups[k].sex == "male" ? coloursOf(groups[k].outcome).light : coloursOf(groups[k].outcome).dark;
    s.points = true;
    s.whereColumn = "point_group";
    s.whereValue = static_cast<double>(k);
    spec.series.push_back(s);
  }
  spec.width = 900;
  spec.height = 560;
  return spec;
}

/// The file name of a plot: no dots or slashes from the column names.
std::string plotName(const std::string& y, const std::string& x) {
  std::string name = y + "-vs-" + x;
  std::replace_if(name.begin(), name.end(), [](char c) { return c == '.' || c == '/'; }, '_');
  return name + ".png";
}

/// Draws with `plotter`, recording an image or gnuplot's trouble (once). False: stop drawing.
bool drawInto(const report::PlotSpec& spec, const std::string& data, const std::string& folder, const std::string& name,
              const std::string& caption, std::vector<report::ReportImage>& images, std::vector<std::string>& notes) {
  const report::PlotResult r = report::Plotter().plot(spec, data, folder + "/plots/" + name);
  if (r.written()) images.push_back({"plots/" + name, caption});
  else if (std::find(notes.begin(), notes.end(), r.message) == notes.end()) notes.push_back(r.message);
  return r.written();
}

/// The group of the detector curves for each row: the first text grid key with 2 to 8 values (the
/// crouch's motion file: its file name) and, in a population of both sexes, the sex.
std::vector<std::string> curveGroups(const StudyPlan& plan, const SweepTable& table, std::string& by) {
  const std::vector<std::string>& header = table.front();
  int key = -1;
  for (const GridAxis& axis : plan.spec.grid) {
    const int c = columnOf(header, axis.key);
    if (c < 0) continue;
    std::set<std::string> values;
    for (std::size_t r = 1; r < table.size(); ++r) values.insert(table[r][c]);
    if (values.size() >= 2 && values.size() <= 8 && std::none_of(values.begin(), values.end(), isNumeric)) {
      key = c;
      break;
    }
  }
  const std::vector<std::string> sexes = sexesOf(table);
  const bool bothSexes = std::set<std::string>(sexes.begin(), sexes.end()).size() > 1;
  by = key >= 0 ? header[key] : "";
  if (bothSexes) by += by.empty() ? "sex" : " and sex";
  std::vector<std::string> groups;
  for (std::size_t r = 1; r < table.size(); ++r) {
    std::string g = key >= 0 ? std::filesystem::path(table[r][key]).stem().string() : "";
    if (bothSexes) g += (g.empty() ? "" : ", ") + sexes[r - 1];
    groups.push_back(g.empty() ? "all runs" : g);
  }
  return groups;
}

/// The scenario's threshold of a detector and whether it acted: the same in every run that recorded it
/// (NaN when the study varies it, and a single line would mislead).
struct ScenarioThreshold {
  double value = NAN;
  bool acting = false;
};

ScenarioThreshold thresholdOf(const std::vector<RunRecord>& records, const DetectorCurves& d) {
  const nlohmann::json::json_pointer at("/safety/panic_detectors/" + d.detector + "/threshold_" + d.unit);
  std::optional<ScenarioThreshold> found;
  for (const RunRecord& r : records) {
    if (!r.summary.is_object() || !r.summary.contains(at)) continue;
    ScenarioThreshold t{r.summary.at(at).get<double>(), false};
    const nlohmann::json& s = r.summary.at("safety");
    if (s.value("enabled", false) && s.contains("detectors"))
      for (const nlohmann::json& name : s.at("detectors")) t.acting = t.acting || name == d.detector;
    if (found && (found->value != t.value || found->acting != t.acting)) return {};
    found = t;
  }
  return found.value_or(ScenarioThreshold{});
}

/// "share of riders caught" or what fits the study.
std::string shareLabel(const StudyPlan& plan) {
  const std::string runs = plan.spec.population ? "riders" : "runs";
  if (plan.spec.expectTrigger == true) return "share of " + runs + " caught";
  if (plan.spec.expectTrigger == false) return "share of " + runs + " with a false alarm";
  return "share of " + runs + " that would fire";
}

}  // namespace

std::string axisLabel(const std::string& column) {
  for (const Figure& f : kHeadlineFigures)
    if (column == f.column) return f.label;
  std::string words = column;
  const std::string unit = unitShown(column);
  for (const auto& [suffix, shown] : kUnits)
    if (endsWith(column, suffix)) {
      words = column.substr(0, column.size() - std::string(suffix).size());
      break;
    }
  std::replace_if(words.begin(), words.end(), [](char c) { return c == '_' || c == '.'; }, ' ');
  return unit.empty() ? words : words + " [" + unit + "]";
}

std::vector<std::string> headlineColumns(const SweepTable& table) {
  std::vector<std::string> out;
  for (const Figure& f : kHeadlineFigures)
    if (const int c = columnOf(table.front(), f.column); c >= 0 && distinctCount(valuesOf(table, c)) >= 1)
      out.push_back(f.column);
  return out;
}

std::vector<report::ReportImage> drawStudyPlots(const StudyPlan& plan, const SweepTable& table,
                                                const std::vector<RunOutcome>& outcomes, const std::string& folder,
                                                std::vector<std::string>& notes) {
  const std::vector<std::string>& header = table.front();
  std::vector<int> keys, figures;
  for (const std::string& name : plan.variedColumns)
    if (const int c = columnOf(header, name); c >= 0 && distinctCount(valuesOf(table, c)) >= 2) keys.push_back(c);
  for (const std::string& name : headlineColumns(table))
    if (const int c = columnOf(header, name); distinctCount(valuesOf(table, c)) >= 2) figures.push_back(c);
  if (keys.empty() || table.size() < 2) return {};
  std::filesystem::create_directories(folder + "/plots");
  std::vector<int> columns = keys;
  columns.insert(columns.end(), figures.begin(), figures.end());
  const std::vector<std::string> sexes = sexesOf(table);
  const std::vector<PointGroup> groups = pointGroups(outcomes, sexes);
  const std::string data = writePointData(table, columns, groups, outcomes, sexes, folder + "/plots/study-points.csv");
  std::vector<report::ReportImage> images;
  if (keys.size() >= 2) {
    const std::string x = header[keys[0]], y = header[keys[1]];
    if (!drawInto(scatter(x, y, groups, "The outcome of each run"), data, folder, "map.png",
                  fmt::format("The outcome of each run over {} and {}", axisLabel(x), axisLabel(y)), images, notes))
      return images;  // gnuplot missing or failing: once is enough
  }
  for (int key : keys) {
    std::size_t drawn = 0;
    const std::vector<double> x = valuesOf(table, key);
    for (int figure : figures) {
      if (figure == key || derivedFrom(valuesOf(table, figure), x) || drawn == kMaxFiguresPerKey) continue;
      const std::string caption = fmt::format("{} against {}", axisLabel(header[figure]), axisLabel(header[key]));
      if (!drawInto(scatter(header[key], header[figure], groups, caption), data, folder,
                    plotName(header[figure], header[key]), caption, images, notes))
        return images;
      ++drawn;
    }
  }
  return images;
}

std::vector<report::ReportImage> drawDetectorCurves(const StudyPlan& plan, const SweepTable& table,
                                                    const std::vector<RunRecord>& records, const std::string& folder,
                                                    std::vector<std::string>& notes) {
  std::string by;
  const std::vector<std::string> groups = curveGroups(plan, table, by);
  SweepTable grouped = table;  // the table with its rows' curve group as a last column
  grouped.front().push_back("curve_group");
  for (std::size_t r = 1; r < grouped.size(); ++r) grouped[r].push_back(groups[r - 1]);
  std::vector<report::ReportImage> images;
  std::filesystem::create_directories(folder + "/plots");
  for (const DetectorCurves& d : detectorCurves(grouped, "curve_group")) {
    const std::string stem = "plots/detector-" + d.detector;
    std::string text = "threshold,share,curve\n";
    report::PlotSpec spec;
    spec.title = fmt::format("{} detector: {} against its threshold", d.detector, shareLabel(plan));
    spec.xColumn = "threshold";
    spec.xLabel = fmt::format("{} detector's threshold [{}]", d.detector, unitShown("_" + d.unit));
    spec.yLabel = shareLabel(plan);
    double lowest = INFINITY, highest = -INFINITY;
    for (const FireRateCurve& c : d.curves)
      for (const auto& [x, share] : c.points) lowest = std::min(lowest, x), highest = std::max(highest, x);
    const double pad = highest > lowest ? 0.05 * (highest - lowest) : 0.05 * std::abs(highest) + 1e-9;
    for (std::size_t g = 0; g < d.curves.size(); ++g) {
      const FireRateCurve& c = d.curves[g];
      if (c.points.empty()) continue;
      // From every run caught left of the lowest peak to none right of the highest: the whole staircase.
      text += fmt::format("{},{},{}\n", report::formatNumber(lowest - pad), report::formatNumber(c.points.front().second), g);
      for (const auto& [x, share] : c.points)
        text += fmt::format("{},{},{}\n", report::formatNumber(x), report::formatNumber(share), g);
      text += fmt::format("{},{},{}\n", report::formatNumber(highest + pad), report::formatNumber(c.points.back().second), g);
      report::PlotSeries line;
      line.column = "share";
      line.label = fmt::format("{} ({} {})", c.group, c.runs, plan.spec.population ? "riders" : "runs");
      line.whereColumn = "curve";
      line.whereValue = static_cast<double>(g);
      spec.series.push_back(line);
    }
    if (spec.series.empty()) continue;
    const ScenarioThreshold t = thresholdOf(records, d);
    if (std::isfinite(t.value) && t.value >= lowest - pad && t.value <= highest + pad)
      spec.verticalMarkers.push_back({t.value, fmt::format("{:g} {}", t.value, unitShown("_" + d.unit))});
    report::writeFileAtomically(folder + "/" + stem + ".csv", text);
    std::string caption = fmt::format(
        "{} detector: the {} whose peak reaches each threshold{}. A normal-riding study's curve is its false-alarm "
        "rate, a panic study's its detection rate.",
        d.detector, shareLabel(plan).substr(std::string("share of ").size()), by.empty() ? "" : ", per " + by);
    if (std::isfinite(t.value)) caption += " The dotted line: the scenario's threshold.";
    if (t.acting)
      caption += " The detector acted in these runs: a run's peak stops where it fired, so above the scenario's "
                 "threshold the curve counts no run.";
    if (!drawInto(spec, folder + "/" + stem + ".csv", folder, "detector-" + d.detector + ".png", caption, images, notes))
      return images;
  }
  return images;
}

}  // namespace ridersim::study

#include "pictures/replay.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/diagnostics.h"
#include "core/interrupt.h"
#include "core/input_file.h"
#include "render/png_io.h"
#include "report/run_folder.h"
#include "scenario/scenario_loader.h"

namespace ridersim::pictures {

namespace {

namespace fs = std::filesystem;

/// Tolerance on the run's time range [s]: requests at its very ends are inside.
constexpr double kTimeTolerance = 1e-9;

[[noreturn]] void fileError(const std::string& file, int line, const std::string& message) {
  Diagnostic d;
  d.file = file;
  d.line = line;
  d.key = "run";
  d.message = message;
  throw InputError(std::vector<Diagnostic>{d});
}

nlohmann::json readSummary(const std::string& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw InputError("run", fmt::format("'{}' is not a folder", folder));
  const std::string path = (fs::path(folder) / "summary.json").string();
  if (!fs::exists(fs::symlink_status(path, ec)))
    throw InputError("run", fmt::format("'{}' holds no finished run: there is no summary.json (a run writes it "
                                        "last; run `ridersim run SCENARIO --out {}` first)",
                                        folder, folder));
  const std::string text = readInputFile(path, kMaxYamlBytes, "a summary.json file");
  try {
    const nlohmann::json summary = nlohmann::json::parse(text);
    if (!summary.contains("scenario_file") || !summary["scenario_file"].is_string())
      fileError(path, 0, "no \"scenario_file\": not a summary written by ridersim run");
    return summary;
  } catch (const nlohmann::json::exception& e) {
    fileError(path, 0, std::string("not valid JSON: ") + e.what());
  }
}

scenario::Scenario scenarioOf(const nlohmann::json& summary, const std::string& summaryPath) {
  std::vector<scenario::ScenarioOverride> overrides;
  if (summary.contains("overrides"))
    for (const nlohmann::json& o : summary["overrides"]) {
      if (!o.is_string()) fileError(summaryPath, 0, "\"overrides\" must list \"key=value\" strings");
      overrides.push_back(scenario::parseOverride(o.get<std::string>()));
    }
  const std::string file = summary["scenario_file"].get<std::string>();
  if (const std::string problem = inputFileProblem(file, kMaxYamlBytes, "a YAML file"); !problem.empty())
    fileError(summaryPath, 0,
              fmt::format("the run's scenario file '{}' cannot be read ({}): the model cannot be rebuilt", file,
                          problem));
  return scenario::loadScenario(file, overrides).scenario;
}

/// Splits a CSV line at commas.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  return out;
}

/// Largest |coordinate| accepted in states.csv: positions in metres and angles in radians of a run of at
/// most an hour at at most 10 m/s stay far below it.
constexpr double kMaxCoordinate = 1e6;

/// One number of states.csv: a plain finite decimal (no NaN, no infinity, no spaces).
double cellValue(const std::string& path, int lineNumber, std::size_t column, const std::string& cell) {
  char* end = nullptr;
  const double value = std::strtod(cell.c_str(), &end);
  if (cell.empty() || std::isspace(static_cast<unsigned char>(cell.front())) || *end != '\0')
    fileError(path, lineNumber, fmt::format("column {}: '{}' is not a number", column + 1, cell));
  if (!std::isfinite(value) || std::abs(value) > kMaxCoordinate)
    fileError(path, lineNumber, fmt::format("column {}: expected a finite number within ±{:g}, found '{}'", column + 1,
                                            kMaxCoordinate, cell));
  return value;
}

}  // namespace

std::vector<sim::RecordedConfiguration> parseStates(std::istream& in, const std::string& path, int nq) {
  std::string line;
  const auto nextLine = [&](int lineNumber) {
    if (!std::getline(in, line)) return false;
    // A run ends every line it writes; a last line without its end was cut (a copy or a disk that
    // stopped short), and its last number may be cut too: "-8.12e-13" read as "-8".
    if (in.eof()) fileError(path, lineNumber, "the last line is cut short (no line end): the file is incomplete");
    if (!line.empty() && line.back() == '\r')
      fileError(path, lineNumber, "the line ends in CR LF (a Windows line ending): expected LF only");
    return true;
  };
  nextLine(1);
  const std::vector<std::string> header = cells(line);
  if (header.empty() || header.front() != "time_s")
    fileError(path, 1, "expected the header \"time_s\" and one column per coordinate (\"chassis_qw,...\"; an older run: \"q0,q1,...\")");
  if (static_cast<int>(header.size()) != nq + 1)
    fileError(path, 1, fmt::format("{} coordinates recorded, but the model rebuilt from the scenario has {}: the "
                                   "scenario or the files it names changed since the run",
                                   header.size() - 1, nq));
  std::vector<sim::RecordedConfiguration> out;
  for (int lineNumber = 2; nextLine(lineNumber); ++lineNumber) {
    std::vector<std::string> row = cells(line);
    const std::size_t count = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
    if (count != header.size()) fileError(path, lineNumber, fmt::format("{} values for {} columns", count, header.size()));
    row.resize(count);  // getline(',') drops an empty last cell ("1,2,"): it is reported as not a number
    std::vector<double> values;
    for (std::size_t c = 0; c < row.size(); ++c) values.push_back(cellValue(path, lineNumber, c, row[c]));
    if (values[0] < 0) fileError(path, lineNumber, fmt::format("time {:g} s is before the start (0 s)", values[0]));
    if (!out.empty() && !(values[0] > out.back().first))
      fileError(path, lineNumber, fmt::format("times must increase: {:g} s follows {:g} s", values[0], out.back().first));
    SimTK::Vector q(nq);
    for (int i = 0; i < nq; ++i) q[i] = values[i + 1];
    out.emplace_back(values[0], q);
  }
  if (out.empty()) fileError(path, 0, "no recorded configuration");
  return out;
}

namespace {

/// states.csv of a run folder: a regular file of at most kMaxCsvBytes, read by parseStates.
std::vector<sim::RecordedConfiguration> readStates(const std::string& path, int nq) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(path, ec)))
    fileError(path, 0, "missing: the run did not finish (an interrupted run leaves only states.csv.part)");
  if (const std::string problem = inputFileProblem(path, kMaxCsvBytes, "a states.csv file"); !problem.empty())
    fileError(path, 0, problem);
  std::ifstream in(path, std::ios::binary);
  if (!in) fileError(path, 0, "cannot open the file");
  return parseStates(in, path, nq);
}

bool namesPngFile(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  std::string lower;
  for (char c : ext) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower == ".png";
}

void checkTimes(const RecordedRun& run, const std::vector<SnapshotRequest>& requests) {
  for (const SnapshotRequest& r : requests)
    if (!(r.time >= run.startTime() - kTimeTolerance && r.time <= run.endTime() + kTimeTolerance))
      throw InputError("--time", fmt::format("{:g} s is outside the run, which recorded {:g} s to {:g} s", r.time,
                                             run.startTime(), run.endTime()));
}

/// The file of each request, after checking that the output can be written.
std::vector<std::string> outputFiles(const ReplayOutput& output, const std::vector<SnapshotRequest>& requests) {
  std::vector<std::string> files;
  if (namesPngFile(output.path)) {
    if (requests.size() != 1)
      throw InputError("--out", fmt::format("'{}' names one file, but {} pictures were asked for: give a folder",
                                            output.path, requests.size()));
    const fs::path parent = fs::path(output.path).parent_path();
    report::createWritableFolder(parent.empty() ? std::string(".") : parent.string(), "--out");
    files.push_back(output.path);
    return files;
  }
  report::createWritableFolder(output.path, "--out");
  for (const SnapshotRequest& r : requests) files.push_back((fs::path(output.path) / snapshotFileName(r)).string());
  return files;
}

}  // namespace

RecordedRun loadRecordedRun(const std::string& folder) {
  const nlohmann::json summary = readSummary(folder);
  RecordedRun run;
  run.folder = folder;
  run.scenario = scenarioOf(summary, (fs::path(folder) / "summary.json").string());
  run.model = sim::buildModel(run.scenario);
  const SimTK::State& defaults = run.model.rig->system().realizeTopology();
  run.configurations = readStates((fs::path(folder) / "states.csv").string(), defaults.getNQ());
  return run;
}

std::vector<ReplayPicture> renderRecordedRun(const RecordedRun& run, const std::vector<SnapshotRequest>& requests,
                                             const ReplayOutput& output, const std::atomic<bool>* interrupt) {
  std::vector<std::string> views;
  for (const SnapshotRequest& r : requests) views.push_back(r.view);
  render::validateViews(views, "--view");
  checkTimes(run, requests);
  render::Renderer renderer(output.width, output.height);  // refuses a bad size before anything is written
  const std::vector<std::string> files = outputFiles(output, requests);

  const model::Rig& rig = *run.model.rig;
  SimTK::State state = rig.system().getDefaultState();
  std::vector<ReplayPicture> pictures;
  for (std::size_t i = 0; i < requests.size() && !interrupted(interrupt); ++i) {
    const sim::RecordedConfiguration& c = nearestConfiguration(run.configurations, requests[i].time);
    render::writePng(renderConfiguration(renderer, rig, c, requests[i].view, state), files[i]);
    pictures.push_back({requests[i], c.first, files[i]});
  }
  return pictures;
}

}  // namespace ridersim::pictures

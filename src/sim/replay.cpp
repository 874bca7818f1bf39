#include "sim/replay.h"

#include "core/interrupt.h"

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/diagnostics.h"
#include "render/png_io.h"
#include "report/run_folder.h"
#include "sim/scenario_loader.h"

namespace ridersim {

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
  if (!fs::is_directory(folder)) throw InputError("run", fmt::format("'{}' is not a folder", folder));
  const std::string path = (fs::path(folder) / "summary.json").string();
  std::ifstream in(path);
  if (!in)
    throw InputError("run", fmt::format("'{}' holds no finished run: there is no summary.json (a run writes it "
                                        "last; run `ridersim run SCENARIO --out {}` first)",
                                        folder, folder));
  try {
    const nlohmann::json summary = nlohmann::json::parse(in);
    if (!summary.contains("scenario_file") || !summary["scenario_file"].is_string())
      fileError(path, 0, "no \"scenario_file\": not a summary written by ridersim run");
    return summary;
  } catch (const nlohmann::json::exception& e) {
    fileError(path, 0, std::string("not valid JSON: ") + e.what());
  }
}

Scenario scenarioOf(const nlohmann::json& summary, const std::string& summaryPath) {
  std::vector<ScenarioOverride> overrides;
  if (summary.contains("overrides"))
    for (const nlohmann::json& o : summary["overrides"]) {
      if (!o.is_string()) fileError(summaryPath, 0, "\"overrides\" must list \"key=value\" strings");
      overrides.push_back(parseOverride(o.get<std::string>()));
    }
  const std::string file = summary["scenario_file"].get<std::string>();
  if (!fs::is_regular_file(file))
    fileError(summaryPath, 0,
              fmt::format("the run's scenario file '{}' is missing: the model cannot be rebuilt", file));
  return loadScenario(file, overrides).scenario;
}

/// Splits a CSV line at commas.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  return out;
}

/// states.csv: a header "time_s,q0,...,q<nq-1>" and one row of numbers per recorded sample.
std::vector<RecordedConfiguration> readStates(const std::string& path, int nq) {
  std::ifstream in(path);
  if (!in)
    fileError(path, 0, "missing: the run did not finish (an interrupted run leaves only states.csv.part)");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = cells(line);
  if (header.empty() || header.front() != "time_s")
    fileError(path, 1, "expected the header \"time_s,q0,q1,...\"");
  if (static_cast<int>(header.size()) != nq + 1)
    fileError(path, 1, fmt::format("{} coordinates recorded, but the model rebuilt from the scenario has {}: the "
                                   "scenario or the files it names changed since the run",
                                   header.size() - 1, nq));
  std::vector<RecordedConfiguration> out;
  for (int lineNumber = 2; std::getline(in, line); ++lineNumber) {
    const std::vector<std::string> row = cells(line);
    if (row.size() != header.size())
      fileError(path, lineNumber, fmt::format("{} values for {} columns", row.size(), header.size()));
    std::vector<double> values;
    for (const std::string& cell : row) {
      char* end = nullptr;
      values.push_back(std::strtod(cell.c_str(), &end));
      if (cell.empty() || *end != '\0') fileError(path, lineNumber, fmt::format("'{}' is not a number", cell));
    }
    SimTK::Vector q(nq);
    for (int i = 0; i < nq; ++i) q[i] = values[i + 1];
    if (!out.empty() && values[0] < out.back().first)
      fileError(path, lineNumber, "times must not decrease");
    out.emplace_back(values[0], q);
  }
  if (out.empty()) fileError(path, 0, "no recorded configuration");
  return out;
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
    createWritableFolder(parent.empty() ? std::string(".") : parent.string(), "--out");
    files.push_back(output.path);
    return files;
  }
  createWritableFolder(output.path, "--out");
  for (const SnapshotRequest& r : requests) files.push_back((fs::path(output.path) / snapshotFileName(r)).string());
  return files;
}

}  // namespace

RecordedRun loadRecordedRun(const std::string& folder) {
  const nlohmann::json summary = readSummary(folder);
  RecordedRun run;
  run.folder = folder;
  run.scenario = scenarioOf(summary, (fs::path(folder) / "summary.json").string());
  run.model = buildModel(run.scenario);
  const SimTK::State& defaults = run.model.rig->system().realizeTopology();
  run.configurations = readStates((fs::path(folder) / "states.csv").string(), defaults.getNQ());
  return run;
}

std::vector<ReplayPicture> renderRecordedRun(const RecordedRun& run, const std::vector<SnapshotRequest>& requests,
                                             const ReplayOutput& output, const std::atomic<bool>* interrupt) {
  std::vector<std::string> views;
  for (const SnapshotRequest& r : requests) views.push_back(r.view);
  validateViews(views, "--view");
  checkTimes(run, requests);
  render::Renderer renderer(output.width, output.height);  // refuses a bad size before anything is written
  const std::vector<std::string> files = outputFiles(output, requests);

  const Rig& rig = *run.model.rig;
  SimTK::State state = rig.system().getDefaultState();
  std::vector<ReplayPicture> pictures;
  for (std::size_t i = 0; i < requests.size() && !interrupted(interrupt); ++i) {
    const RecordedConfiguration& c = nearestConfiguration(run.configurations, requests[i].time);
    render::writePng(renderConfiguration(renderer, rig, c, requests[i].view, state), files[i]);
    pictures.push_back({requests[i], c.first, files[i]});
  }
  return pictures;
}

}  // namespace ridersim

// ridersim._ridersim.sweep: a study run locally (study/run_executor.h), resumable from its folder as
// `ridersim sweep` is, its rows handed to Python as sweep.csv's cells.

#include <algorithm>
#include <chrono>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include <pybind11/stl.h>

#include "python/bindings.h"
#include "python/interruptible_call.h"
#include "report/folder_lock.h"
#include "study/run_executor.h"
#include "study/study_loader.h"
#include "study/sweep_report.h"
#include "study/sweep_table.h"

namespace py = pybind11;

namespace ridersim::python {

namespace {

using namespace study;
using Clock = std::chrono::steady_clock;

/// One record per run of the plan, by index; a run not done has an empty id.
struct SweepOutcome {
  std::vector<RunRecord> records;
  int resumed = 0;
};

/// The study's runs into `folder` (locked; results/ keeps each finished run, so the same call
/// resumes), as `ridersim sweep` computes them (src/cli/sweep_command.cpp); sweep.csv, its plots and
/// report.html are written when `writeReport` and every run is done.
SweepOutcome runStudy(const StudyPlan& plan, const std::string& folder, int jobs, bool keepRuns, bool writeReport,
                      const std::atomic<bool>* interrupt) {
  // runLocally() waits for any child of the process (waitpid(-1)): two studies at once, from two
  // Python threads, would take each other's runs. One at a time; the second waits for the first.
  static std::mutex oneStudyAtATime;
  const std::lock_guard<std::mutex> held(oneStudyAtATime);
  const auto start = Clock::now();
  const report::FolderLock lock(folder, "outputs");
  const ResultStore store(folder + "/results");
  store.create();
  SweepOutcome outcome;
  outcome.records.resize(plan.runs.size());
  std::vector<int> pending;
  for (const PlannedRun& run : plan.runs) {
    if (std::optional<RunRecord> r = store.load(run.id, runFingerprint(plan, run))) outcome.records[run.index] = *r;
    else pending.push_back(run.index);
  }
  outcome.resumed = static_cast<int>(plan.runs.size() - pending.size());
  ExecuteOptions execute;
  execute.resultsFolder = folder + "/results";
  if (keepRuns) execute.runsFolder = folder + "/runs";
  execute.interrupt = interrupt;
  ExecutionListener listener;
  listener.finished = [&](const RunRecord& r) {
    store.save(r);
    outcome.records[r.index] = r;
  };
  runLocally(plan, pending, jobs, execute, listener);
  const bool complete = std::none_of(outcome.records.begin(), outcome.records.end(),
                                     [](const RunRecord& r) { return r.id.empty(); });
  if (complete && writeReport)
    writeSweep(plan, outcome.records,
               SweepExecution{"local", jobs, std::chrono::duration<double>(Clock::now() - start).count(), outcome.resumed},
               folder);
  return outcome;
}

StudyPlan planOf(const std::string& file, const std::string& text) {
  StudyPlan plan = planStudy(text.empty() ? loadStudy(file) : parseStudy(text, file));
  checkPlan(plan);
  return plan;
}

py::dict sweep(const std::string& file, const std::string& text, const std::string& folder, int jobs, bool keepRuns,
               bool writeReport) {
  if (jobs < 1) throw InputError("jobs", fmt::format("expected at least 1 run at a time, found {}", jobs));
  const StudyPlan plan = planOf(file, text);
  const SweepOutcome outcome = callInterruptibly([&](const std::atomic<bool>* interrupt) {
    return runStudy(plan, folder, jobs, keepRuns, writeReport, interrupt);
  });
  // The table sweep.csv is: its header first, and without the columns no run has a value in.
  SweepTable table{sweepColumns(plan)};
  int missing = 0;
  for (const PlannedRun& run : plan.runs) {
    const RunRecord& r = outcome.records[run.index];
    if (r.id.empty()) ++missing;
    else table.push_back(sweepRow(run, r));
  }
  table = withoutEmptyColumns(table);
  py::dict out;
  out["name"] = plan.spec.name;
  out["columns"] = table.front();
  out["rows"] = std::vector<std::vector<std::string>>(table.begin() + 1, table.end());
  out["missing"] = missing;
  out["resumed"] = outcome.resumed;
  return out;
}

}  // namespace

void bindStudy(py::module_& m) {
  m.def("sweep", &sweep, py::arg("file"), py::arg("text"), py::arg("folder"), py::arg("jobs"), py::arg("keep_runs"),
        py::arg("write_report"),
        "The study in `file` (or, if `text` is not empty, the study YAML `text` standing for `file`) run on "
        "`jobs` processes into `folder`; a dict of name, columns, rows (sweep.csv's cells), missing (runs not "
        "done) and resumed. Raises InputError for a bad study, KeyboardInterrupt on Ctrl-C (the runs done "
        "are kept in the folder: the same call resumes).");
  m.def("default_jobs", [] { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); },
        "Runs at a time by default: every core, as `ridersim sweep`.");
}

}  // namespace ridersim::python

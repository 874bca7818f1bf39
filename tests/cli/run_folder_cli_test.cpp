// `ridersim run` against a careless or hostile user (issue 14): one run per folder, a folder another
// run holds refused at once, writes that fail reported as I/O errors naming the file, and a signal in
// any phase (building the model, simulating, drawing) ending the run within a second.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli/background_cli.h"
#include "cli/run_cli.h"
#include "core/paths.h"
#include "sim/sim_test_support.h"

namespace ridersim {
namespace {

namespace fs = std::filesystem;
using test::BackgroundCli;
using test::freshFolder;
using test::readAll;

const std::string kScenarioA = dataPath("scenarios/A-setpoint-still-driver.yaml");

std::vector<std::string> runA(const std::string& folder, std::vector<std::string> sets) {
  std::vector<std::string> args{"run", kScenarioA, "--out", folder};
  for (const std::string& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  return args;
}

nlohmann::json summaryOf(const std::string& folder) { return nlohmann::json::parse(readAll(folder + "/summary.json")); }

/// Every entry under `folder`, relative to it.
std::set<std::string> listing(const std::string& folder) {
  std::set<std::string> all;
  for (const auto& e : fs::recursive_directory_iterator(folder)) all.insert(fs::relative(e.path(), folder).string());
  return all;
}

int exitStatus(int waitStatus) { return WIFEXITED(waitStatus) ? WEXITSTATUS(waitStatus) : -1; }

TEST(RunFolderCli, ASecondRunIntoAFolderInUseStopsAtOnceNamingTheHolderAndTheFirstRunStaysWhole) {
  const std::string folder = freshFolder("held");
  BackgroundCli first(runA(folder, {"duration_s=4", "subject.mass_kg=70"}), folder + ".first.log");
  ASSERT_TRUE(first.waitFor("  simulating\n")) << first.output();
  const auto start = std::chrono::steady_clock::now();
  const test::CliResult second = test::runCli("run '" + kScenarioA + "' --out '" + folder +
                                              "' --set duration_s=4 --set subject.mass_kg=75");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(second.status, 2) << second.out;
  EXPECT_LT(seconds, 10.0) << "the second run must not wait for the first";  // loading only
  EXPECT_NE(second.out.find("'" + folder + "' is in use by process " + std::to_string(first.pid())),
            std::string::npos)
      << second.out;
  ASSERT_EQ(exitStatus(first.wait()), 0) << first.output();
  // The folder holds the first run only: its summary and every table agree on the 70 kg rider.
  const nlohmann::json s = summaryOf(folder);
  EXPECT_EQ(s["status"], "complete");
  EXPECT_DOUBLE_EQ(s["subject"]["mass_kg"].get<double>(), 70.0);
  for (const auto& entry : listing(folder)) EXPECT_EQ(entry.find(".part"), std::string::npos) << entry;
}

// A full disk: a small tmpfs (root only, as in CI). The first write that fails ends the writing,
// names its file, exits 1 (not the bad-input 2), and the small summary still says io_error.
TEST(RunFolderCli, AFullDiskEndsTheRunAsAnIoErrorNamingTheFileThatFilledIt) {
  if (geteuid() != 0) GTEST_SKIP() << "mounting a small tmpfs needs root (CI runs as root)";
  const std::string disk = freshFolder("fulldisk");
  fs::create_directories(disk);
  if (mount("tmpfs", disk.c_str(), "tmpfs", 0, "size=192k") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
  const std::string folder = disk + "/run";
  const test::CliResult r = test::runCli("run '" + kScenarioA + "' --out '" + folder + "' --set duration_s=3");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("No space left on device"), std::string::npos) << r.out;
  if (fs::exists(folder + "/summary.json")) {
    const nlohmann::json s = summaryOf(folder);
    EXPECT_EQ(s["status"], "io_error");
    const std::string file = s["io_error"]["file"].get<std::string>();
    EXPECT_NE(r.out.find(file), std::string::npos) << "stderr and summary name the same file: " << file;
    EXPECT_FALSE(fs::exists(folder + "/" + fs::path(file).filename().string() + ".part"));
  } else {
    ADD_FAILURE() << "no summary.json, although a few kB were left: " << r.out;
  }
  umount(disk.c_str());
}

/// `ridersim run ...` with the file-size limit at `kilobytes` (and SIGXFSZ ignored, so that a write
/// past the limit fails with EFBIG, as on a full disk, instead of killing the process).
test::CliResult runWithFileSizeLimit(int kilobytes, const std::string& arguments) {
  return test::runCommand("bash -c \"trap '' XFSZ; ulimit -f " + std::to_string(kilobytes) + "; exec '" +
                          RIDERSIM_CLI + "' " + arguments + "\"");
}

TEST(RunFolderCli, ATableThatCannotBeWrittenIsAnIoErrorNamingThatTable) {
  const std::string folder = freshFolder("efbig");
  // 3 s of A at 200 Hz: timeseries.csv, the first table written, is about 270 kB.
  const test::CliResult r = runWithFileSizeLimit(150, "run '" + kScenarioA + "' --out '" + folder +
                                                          "' --set duration_s=3");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("cannot write '" + folder + "/timeseries.csv': File too large"), std::string::npos) << r.out;
  const nlohmann::json s = summaryOf(folder);
  EXPECT_EQ(s["status"], "io_error");
  EXPECT_EQ(s["io_error"]["file"], folder + "/timeseries.csv");
  EXPECT_FALSE(fs::exists(folder + "/timeseries.csv"));
  EXPECT_FALSE(fs::exists(folder + "/timeseries.csv.part"));
  EXPECT_FALSE(fs::exists(folder + "/states.csv"));  // the writing stopped at the first failure
}

TEST(RunFolderCli, APictureThatCannotBeWrittenIsAnIoErrorNotBadInput) {
  const std::string folder = freshFolder("pngfail");
  // 0.6 s of A: every table fits in 80 kB; a 1280 x 720 snapshot (about 100 kB) does not.
  const test::CliResult r = runWithFileSizeLimit(80, "run '" + kScenarioA + "' --out '" + folder +
                                                         "' --set duration_s=0.6 --set 'outputs.snapshots.times_s=[0.5]'");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("error: cannot write '" + folder + "/snapshots/side-t0.50.png': "), std::string::npos) << r.out;
  const nlohmann::json s = summaryOf(folder);
  EXPECT_EQ(s["status"], "io_error");
  EXPECT_EQ(s["io_error"]["file"], folder + "/snapshots/side-t0.50.png");
  EXPECT_TRUE(fs::exists(folder + "/timeseries.csv"));  // the tables were written before
}

TEST(RunFolderCli, AnErrorFoundAfterTheStartNeverCostsThePreviousRun) {
  // The previous run is replaced only by a new run's honest record; a failure of the summary itself
  // (nothing can be written at all) leaves it as it was.
  const std::string folder = freshFolder("keepprevious");
  ASSERT_EQ(test::runCli("run '" + kScenarioA + "' --out '" + folder + "' --set duration_s=0.5").status, 0);
  const std::string before = readAll(folder + "/summary.json");
  const test::CliResult r = runWithFileSizeLimit(0, "run '" + kScenarioA + "' --out '" + folder +
                                                        "' --set duration_s=0.5");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(readAll(folder + "/summary.json"), before);
  EXPECT_FALSE(fs::exists(folder + "/.ridersim-staging"));
}

// ----- names are names, never paths -----

TEST(RunFolderCli, AScenarioNameThatIsAPathTouchesNothingThere) {
  // A folder of the user's, with the names a run would delete: untouched by a run named after it.
  const std::string victim = freshFolder("victim");
  fs::create_directories(victim + "/plots");
  std::ofstream(victim + "/plots/figure.png") << "the user's";
  std::ofstream(victim + "/summary.json") << "{}";
  const std::set<std::string> before = listing(victim);
  const std::string cwd = freshFolder("cwd");
  fs::create_directories(cwd + "/work");
  for (const std::string& name : {victim, std::string("../../escaped"), std::string(""), std::string("..")}) {
    const test::CliResult r = test::runCommand("cd '" + cwd + "/work' && '" + RIDERSIM_CLI + "' run '" + kScenarioA +
                                               "' --set 'name=\"" + name + "\"' --set duration_s=0.2");
    EXPECT_EQ(r.status, 2) << name << ": " << r.out;
    EXPECT_NE(r.out.find("error: name: "), std::string::npos) << r.out;
  }
  EXPECT_EQ(listing(victim), before);
  EXPECT_EQ(readAll(victim + "/plots/figure.png"), "the user's");
  EXPECT_TRUE(listing(cwd) == std::set<std::string>{"work"}) << "nothing created beside the working folder";
  EXPECT_FALSE(fs::exists(fs::path(cwd).parent_path() / "escaped")) << "nothing created above it";
}

// ----- a signal in each phase -----

/// Starts A into `folder` with `sets`, waits for the phase line `phase`, sends `sig`; returns the
/// wait status and the seconds to the end.
std::pair<int, double> signalInPhase(const std::string& folder, const std::string& phase, int sig,
                                     std::vector<std::string> sets) {
  BackgroundCli run(runA(folder, std::move(sets)), folder + ".log");
  EXPECT_TRUE(run.waitFor(phase)) << run.output();
  const auto result = run.signalAndWait(sig);
  std::cerr << run.output();
  return result;
}

TEST(RunFolderCli, ASignalWhileTheModelIsBuiltEndsTheRunAndTouchesNothing) {
  const std::string folder = freshFolder("sigload");
  // The "running" line is printed when the scenario is loaded, before the model is built, its standing
  // force measured and its controller designed (D's segmented driver: some tenths of a second).
  BackgroundCli run({"run", dataPath("scenarios/D-panic-crouch-safety.yaml"), "--out", folder}, folder + ".log");
  ASSERT_TRUE(run.waitFor("running ")) << run.output();
  const auto [status, seconds] = run.signalAndWait(SIGTERM);
  EXPECT_EQ(exitStatus(status), 1) << run.output();
  EXPECT_LT(seconds, 1.5);
  EXPECT_NE(run.output().find("interrupted"), std::string::npos) << run.output();
  if (run.output().find("  simulating\n") == std::string::npos)  // the signal came before the simulation
    EXPECT_FALSE(fs::exists(folder)) << "nothing is touched before the simulation";
}

TEST(RunFolderCli, ASignalWhileThePicturesAreDrawnEndsTheRunWithinASecondAsInterrupted) {
  const std::string folder = freshFolder("sigdraw");
  // A short run with a picture every 0.02 s: about 50 pictures, several seconds of drawing.
  const auto [status, seconds] = signalInPhase(folder, "  drawing\n", SIGINT,
                                               {"duration_s=1", "outputs.snapshots.every_s=0.02"});
  EXPECT_EQ(exitStatus(status), 1);
  EXPECT_LT(seconds, 1.0);
  const nlohmann::json s = summaryOf(folder);
  EXPECT_EQ(s["status"], "interrupted");
  EXPECT_NE(s["message"].get<std::string>().find("pictures"), std::string::npos);
  EXPECT_TRUE(s["partial_outputs"].get<bool>());
  EXPECT_TRUE(fs::exists(folder + "/timeseries.csv"));  // the tables were complete
}

TEST(RunFolderCli, ASecondSignalExitsAtOnce) {
  const std::string folder = freshFolder("sigtwice");
  BackgroundCli run(runA(folder, {"duration_s=120"}), folder + ".log");
  ASSERT_TRUE(run.waitFor("  simulating\n")) << run.output();
  // Two different signals, so that they cannot merge into one pending signal, sent together, so that
  // the second comes before the orderly stop the first asks for has ended the run.
  kill(run.pid(), SIGINT);
  const auto [status, seconds] = run.signalAndWait(SIGTERM);
  EXPECT_EQ(exitStatus(status), 130);
  EXPECT_LT(seconds, 1.0);
}

}  // namespace
}  // namespace ridersim

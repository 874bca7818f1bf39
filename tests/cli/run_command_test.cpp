// `ridersim run`: exit statuses, and no output that looks complete after an interruption or a kill.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli/background_cli.h"
#include "cli/run_cli.h"
#include "core/paths.h"
#include "sim/sim_test_support.h"

namespace ridersim {
namespace {

namespace fs = std::filesystem;
using test::freshFolder;
using test::readAll;
using test::runCli;

/// Starts a long run of scenario A into `folder`, waits until it is simulating (it has said so, after
/// building its model), lets it simulate some seconds, then sends `sig`. Returns the wait status and
/// how long it took to end after the signal [s].
std::pair<int, double> interruptRun(const std::string& folder, int sig) {
  test::BackgroundCli run({"run", dataPath("scenarios/A-setpoint-still-driver.yaml"), "--out", folder, "--set",
                           "duration_s=120"},
                          folder + ".log");
  EXPECT_TRUE(run.waitFor("  simulating\n")) << run.output();
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // some seconds simulated
  return run.signalAndWait(sig);
}

TEST(RunCommand, SigintFlushesMarksTheRunInterruptedAndLeavesNoCompleteLookingFile) {
  const std::string folder = freshFolder("sigint");
  const auto [status, seconds] = interruptRun(folder, SIGINT);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_LT(seconds, 5.0);  // promptly
  const nlohmann::json s = nlohmann::json::parse(readAll(folder + "/summary.json"));
  EXPECT_EQ(s["status"], "interrupted");
  EXPECT_LT(s["end_time_s"].get<double>(), 120.0);
  EXPECT_FALSE(fs::exists(folder + "/timeseries.csv"));
  EXPECT_FALSE(fs::exists(folder + "/joint_angles.mot"));
  ASSERT_TRUE(fs::exists(folder + "/timeseries.csv.part"));
  EXPECT_GT(fs::file_size(folder + "/timeseries.csv.part"), 1000u);  // flushed what it had
}

TEST(RunCommand, KilledRunLeavesNoOutputThatLooksComplete) {
  const std::string folder = freshFolder("sigkill");
  const auto [status, seconds] = interruptRun(folder, SIGKILL);
  (void)seconds;
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_FALSE(fs::exists(folder + "/summary.json"));
  for (const char* f : {"timeseries.csv", "joint_angles.mot", "joint_loads.csv", "events.csv"})
    EXPECT_FALSE(fs::exists(folder + "/" + f)) << f;
}

TEST(RunCommand, ARunIntoAFolderOfAKilledRunReplacesItWhole) {
  const std::string folder = freshFolder("rerun");
  interruptRun(folder, SIGKILL);
  const auto r = runCli("run " + dataPath("scenarios/A-setpoint-still-driver.yaml") + " --out " + folder +
                        " --set duration_s=1.5");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const auto& e : fs::directory_iterator(folder)) EXPECT_NE(e.path().extension(), ".part") << e.path();
  const nlohmann::json s = nlohmann::json::parse(readAll(folder + "/summary.json"));
  EXPECT_EQ(s["status"], "complete");
  EXPECT_DOUBLE_EQ(s["duration_s"].get<double>(), 1.5);
}

TEST(RunCommand, ExitStatusIs1ForAFallAnd2ForBadInput) {
  const std::string scenario = dataPath("scenarios/A-setpoint-still-driver.yaml");
  const auto fell = runCli("run " + scenario + " --out " + freshFolder("fell") +
                           " --set 'controller.gains=[-300, -20, -60, -20]'");
  EXPECT_EQ(fell.status, 1) << fell.out;
  EXPECT_NE(fell.out.find("fell"), std::string::npos);
  const auto bad = runCli("run " + scenario + " --out " + freshFolder("bad") + " --set subject.mass_kg=-70");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("subject.mass_kg"), std::string::npos) << bad.out;
  EXPECT_EQ(runCli("run /nonexistent/scenario.yaml").status, 2);
  EXPECT_EQ(runCli("run " + scenario + " --set nonsense").status, 2);
  EXPECT_EQ(runCli("run " + scenario + " --out /proc/ridersim-cannot-write-here").status, 2);
}

// Without ffmpeg on PATH a run with a film still completes (exit status 0) and says it skipped the film.
TEST(RunCommand, AFilmWithoutFfmpegIsSkippedWithAWarningNotAnError) {
  const std::string folder = freshFolder("film_without_ffmpeg");
  const std::string emptyBin = freshFolder("film_empty_bin");
  fs::create_directories(emptyBin);
  const auto r = test::runCommand("PATH='" + emptyBin + "' '" + RIDERSIM_CLI + "' run " +
                                  dataPath("scenarios/A-setpoint-still-driver.yaml") + " --out " + folder +
                                  " --set duration_s=0.1 --set outputs.plots=false --set 'outputs.video={fps: 25}'");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("warning: film 'run.mp4' skipped: ffmpeg not found"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(folder + "/run.mp4"));
  const nlohmann::json s = nlohmann::json::parse(readAll(folder + "/summary.json"));
  EXPECT_EQ(s["pictures"]["video"]["status"], "skipped");
}

}  // namespace
}  // namespace ridersim

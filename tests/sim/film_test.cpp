// outputs.video: run.mp4 of a run, checked with ffprobe; without ffmpeg, or with a failing one, the
// run still completes and its summary says what became of the film.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/paths.h"
#include "outputs/single_run.h"
#include "report/film_probe.h"
#include "scenario/scenario_loader.h"
#include "sim_test_support.h"

namespace ridersim {
namespace {

namespace fs = std::filesystem;
using test::readAll;

/// A 0.4 s run of scenario A (no plots: they are not what is tested) with a 25 fps film.
outputs::RunResult runFilmed(const std::string& folder, const std::string& video) {
  const scenario::Scenario sc = scenario::loadScenario(dataPath("scenarios/A-setpoint-still-driver.yaml"),
                                   {{"duration_s", "0.4"}, {"outputs.plots", "false"}, {"outputs.video", video}})
                          .scenario;
  outputs::RunOptions options;
  options.outputFolder = folder;
  return outputs::runScenario(sc, options);
}

/// Sets PATH for the life of the object.
class PathSetting {
 public:
  explicit PathSetting(const std::string& path) : saved_(std::getenv("PATH") ? std::getenv("PATH") : "") {
    ::setenv("PATH", path.c_str(), 1);
  }
  ~PathSetting() { ::setenv("PATH", saved_.c_str(), 1); }
  PathSetting(const PathSetting&) = delete;
  PathSetting& operator=(const PathSetting&) = delete;

 private:
  std::string saved_;
};

nlohmann::json summaryOf(const std::string& folder) { return nlohmann::json::parse(readAll(folder + "/summary.json")); }

// Frames at t = 0, 1/fps, ..., up to the end (both ends included): 0.4 s at 25 fps is 11 frames, each
// shown 1/25 s, so the film lasts 11/25 = 0.44 s.
TEST(Film, HasOneFramePerPeriodFromStartToEndAndIsShownInTheReport) {
  const std::string folder = test::freshFolder("film");
  const outputs::RunResult r = runFilmed(folder, "{fps: 25, view: follow, width_px: 160, height_px: 90}");
  ASSERT_EQ(r.status, sim::RunStatus::Complete) << r.message;
  ASSERT_TRUE(fs::exists(folder + "/run.mp4"));
  const test::FilmProbe probe = test::probeFilm(folder + "/run.mp4");
  test::expectFilm(probe, 11, 160, 90, 25);
  EXPECT_NEAR(probe.duration, 0.44, 1e-6);  // as the rule above says

  const nlohmann::json video = summaryOf(folder)["pictures"]["video"];
  EXPECT_EQ(video["status"], "written") << video;
  EXPECT_EQ(video["file"], "run.mp4");
  EXPECT_EQ(video["frames"], 11);
  EXPECT_EQ(video["fps"], 25);
  EXPECT_NEAR(video["duration_s"].get<double>(), 0.44, 1e-12);
  const std::string html = readAll(folder + "/report.html");
  // Carried inside the page (it is far below the 8 MB limit), its first frame as the poster.
  EXPECT_NE(html.find("<video controls preload=\"metadata\" src=\"data:video/mp4;base64,"), std::string::npos);
  EXPECT_NE(html.find("poster=\"data:image/png;base64,"), std::string::npos);
  EXPECT_TRUE(fs::exists(folder + "/run-poster.png"));
  EXPECT_EQ(video["poster"], "run-poster.png");
  for (const auto& e : fs::directory_iterator(folder)) {
    EXPECT_NE(e.path().extension(), ".part") << e.path();
    EXPECT_NE(e.path().extension(), ".log") << e.path();
  }
}

TEST(Film, WithoutFfmpegTheRunCompletesAndSaysTheFilmWasSkipped) {
  const std::string folder = test::freshFolder("film_skipped");
  const std::string emptyBin = test::freshFolder("film_empty_bin");
  fs::create_directories(emptyBin);
  outputs::RunResult r;
  {
    const PathSetting noFfmpeg(emptyBin);
    r = runFilmed(folder, "{fps: 25}");
  }
  ASSERT_EQ(r.status, sim::RunStatus::Complete) << r.message;
  EXPECT_FALSE(fs::exists(folder + "/run.mp4"));
  const nlohmann::json video = summaryOf(folder)["pictures"]["video"];
  EXPECT_EQ(video["status"], "skipped") << video;
  EXPECT_NE(video["reason"].get<std::string>().find("ffmpeg not found"), std::string::npos) << video;
  const std::string html = readAll(folder + "/report.html");
  EXPECT_EQ(html.find("<video"), std::string::npos);
  EXPECT_NE(html.find("ffmpeg not found"), std::string::npos);  // in the notes
}

TEST(Film, AFailingFfmpegLeavesNoFilmAndTheSummarySaysWhy) {
  const std::string folder = test::freshFolder("film_failed");
  const std::string bin = test::freshFolder("film_failing_bin");
  fs::create_directories(bin);
  std::ofstream(bin + "/ffmpeg") << "#!/bin/sh\necho 'Conversion failed!' >&2\nexit 1\n";
  fs::permissions(bin + "/ffmpeg", fs::perms::owner_all);
  outputs::RunResult r;
  {
    const PathSetting failing(bin + ":/bin:/usr/bin");
    r = runFilmed(folder, "{fps: 25}");
  }
  ASSERT_EQ(r.status, sim::RunStatus::Complete) << r.message;
  EXPECT_FALSE(fs::exists(folder + "/run.mp4"));
  EXPECT_FALSE(fs::exists(folder + "/run.mp4.part"));
  const nlohmann::json video = summaryOf(folder)["pictures"]["video"];
  EXPECT_EQ(video["status"], "failed") << video;
  EXPECT_NE(video["reason"].get<std::string>().find("Conversion failed!"), std::string::npos) << video;
  EXPECT_EQ(readAll(folder + "/report.html").find("<video"), std::string::npos);
}

}  // namespace
}  // namespace ridersim

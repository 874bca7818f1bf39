// VideoEncoder: frames piped to ffmpeg become an H.264 MP4 under its final name only when ffmpeg
// succeeded; a missing, failing or abandoned ffmpeg leaves no file and never ends the process.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/diagnostics.h"
#include "report/film_probe.h"
#include "report/video_encoder.h"
#include "../support/temp_folder.h"

namespace ridersim::report {
namespace {

namespace fs = std::filesystem;

/// A frame whose colour changes with `k`, so that the encoder cannot merge frames.
render::Image frame(int width, int height, int k) {
  return render::Image(width, height, render::Rgba8{static_cast<std::uint8_t>(20 * k), 90, 200, 255});
}

std::string fakeFfmpeg(const test::TempFolder& folder, const std::string& body) {
  const std::string file = folder / "fake-ffmpeg";
  std::ofstream(file) << "#!/bin/sh\n" << body << '\n';
  fs::permissions(file, fs::perms::owner_all);
  return file;
}

TEST(VideoEncoder, WritesEveryFrameAtTheRateAsH264InYuv420p) {
  test::TempFolder folder;
  VideoEncoder film(folder / "film.mp4", 64, 48, 10);
  ASSERT_TRUE(film.running()) << "ffmpeg not on PATH: ./setup.sh installs it";
  for (int k = 0; k < 7; ++k) ASSERT_TRUE(film.addFrame(frame(64, 48, k)));
  const VideoResult r = film.finish();
  ASSERT_TRUE(r.written()) << r.message;
  EXPECT_EQ(r.frames, 7);
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"film.mp4"});  // no .part, no log
  test::expectFilm(test::probeFilm(folder / "film.mp4"), 7, 64, 48, 10);
}

TEST(VideoEncoder, AMissingFfmpegIsAResultNamingThePackage) {
  test::TempFolder folder;
  VideoEncoder film(folder / "film.mp4", 64, 48, 10, "ridersim-no-such-ffmpeg");
  EXPECT_FALSE(film.running());
  EXPECT_FALSE(film.addFrame(frame(64, 48, 0)));
  const VideoResult r = film.finish();
  EXPECT_EQ(r.status, VideoResult::Status::ToolMissing);
  EXPECT_NE(r.message.find("ffmpeg not found"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("apt install ffmpeg"), std::string::npos) << r.message;
  EXPECT_TRUE(folder.entries().empty());
}

// One that exits at once without reading: the frames (larger than a socket's buffer) meet a closed
// pipe, which must be an error status here and not a SIGPIPE ending the test process.
TEST(VideoEncoder, AnFfmpegThatFailsLeavesNoFileAndIsQuoted) {
  test::TempFolder folder;
  VideoEncoder film(folder / "film.mp4", 640, 360, 25, fakeFfmpeg(folder, "echo 'Unknown encoder libx264' >&2; exit 1"));
  ASSERT_TRUE(film.running());
  bool refused = false;
  for (int k = 0; k < 20 && !refused; ++k) refused = !film.addFrame(frame(640, 360, k));
  EXPECT_TRUE(refused);
  const VideoResult r = film.finish();
  EXPECT_EQ(r.status, VideoResult::Status::ToolFailed);
  EXPECT_NE(r.message.find("status 1"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("Unknown encoder libx264"), std::string::npos) << r.message;
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"fake-ffmpeg"});
}

TEST(VideoEncoder, AnFfmpegThatSucceedsWithoutAFilmIsAFailure) {
  test::TempFolder folder;
  VideoEncoder film(folder / "film.mp4", 64, 48, 25, fakeFfmpeg(folder, "cat >/dev/null; exit 0"));
  EXPECT_TRUE(film.addFrame(frame(64, 48, 0)));
  const VideoResult r = film.finish();
  EXPECT_EQ(r.status, VideoResult::Status::ToolFailed);
  EXPECT_NE(r.message.find("wrote no film"), std::string::npos) << r.message;
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"fake-ffmpeg"});
}

TEST(VideoEncoder, AnAbortedOrAbandonedFilmLeavesNoFile) {
  test::TempFolder folder;
  {
    VideoEncoder film(folder / "film.mp4", 64, 48, 25);
    ASSERT_TRUE(film.addFrame(frame(64, 48, 0)));
    const VideoResult r = film.abort("interrupted by a signal");
    EXPECT_EQ(r.status, VideoResult::Status::Aborted);
    EXPECT_NE(r.message.find("interrupted by a signal"), std::string::npos) << r.message;
  }
  {
    VideoEncoder film(folder / "other.mp4", 64, 48, 25);
    ASSERT_TRUE(film.addFrame(frame(64, 48, 0)));
  }  // destroyed unfinished
  EXPECT_TRUE(folder.entries().empty());
}

TEST(VideoEncoder, AFrameOfAnotherSizeIsRefused) {
  test::TempFolder folder;
  VideoEncoder film(folder / "film.mp4", 64, 48, 25);
  EXPECT_THROW(film.addFrame(frame(32, 48, 0)), InputError);
}

}  // namespace
}  // namespace ridersim::report

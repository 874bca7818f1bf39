#pragma once
// What ffprobe (Debian: ffmpeg) reads from a film: frames counted by decoding, size, frame rate and
// duration. For the tests of run.mp4.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

namespace ridersim::test {

struct FilmProbe {
  bool read = false;       ///< ffprobe ran and printed its JSON
  int frames = 0;          ///< decoded frames of the first video stream
  int width = 0, height = 0;
  std::string frameRate;   ///< e.g. "25/1"
  std::string codec;       ///< e.g. "h264"
  std::string pixelFormat; ///< e.g. "yuv420p"
  double duration = 0;     ///< of the container [s]
  std::string output;      ///< what ffprobe printed
};

/// Probes the film at `path` (a path without single quotes: it is quoted for the shell).
inline FilmProbe probeFilm(const std::string& path) {
  FilmProbe probe;
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height,r_frame_rate,codec_name,pix_fmt -show_entries format=duration -of json '" +
      path + "' 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return probe;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) probe.output.append(buffer, n);
  if (::pclose(pipe) != 0) return probe;
  const nlohmann::json j = nlohmann::json::parse(probe.output, nullptr, false);
  if (!j.is_object() || !j.contains("streams") || j["streams"].empty()) return probe;
  const nlohmann::json& s = j["streams"][0];
  probe.frames = std::stoi(s.value("nb_read_frames", "0"));
  probe.width = s.value("width", 0);
  probe.height = s.value("height", 0);
  probe.frameRate = s.value("r_frame_rate", "");
  probe.codec = s.value("codec_name", "");
  probe.pixelFormat = s.value("pix_fmt", "");
  probe.duration = std::stod(j["format"].value("duration", "0"));
  probe.read = true;
  return probe;
}

/// Expects (gtest) `probe` to have read an H.264 film in yuv420p, as browsers play it, of `frames`
/// frames of `width` x `height` at `fps` frames per second, lasting frames / fps seconds.
inline void expectFilm(const FilmProbe& probe, int frames, int width, int height, int fps) {
  ASSERT_TRUE(probe.read) << probe.output;
  EXPECT_EQ(probe.frames, frames);
  EXPECT_EQ(probe.width, width);
  EXPECT_EQ(probe.height, height);
  EXPECT_EQ(probe.frameRate, std::to_string(fps) + "/1");
  EXPECT_EQ(probe.codec, "h264");
  EXPECT_EQ(probe.pixelFormat, "yuv420p");
  EXPECT_NEAR(probe.duration, static_cast<double>(frames) / fps, 1e-6);
}

}  // namespace ridersim::test

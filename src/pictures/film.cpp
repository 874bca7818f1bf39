#include "pictures/film.h"

#include <chrono>
#include <filesystem>

#include "core/interrupt.h"
#include "pictures/snapshots.h"

namespace ridersim::pictures {

FilmStatus filmStatusOf(report::VideoResult::Status status) {
  using Status = report::VideoResult::Status;
  switch (status) {
    case Status::Written: return FilmStatus::Written;
    case Status::ToolMissing: return FilmStatus::Skipped;
    case Status::Aborted: return FilmStatus::Interrupted;
    case Status::ToolFailed: break;
  }
  return FilmStatus::Failed;
}

nlohmann::json FilmOutcome::summary(const scenario::VideoSpec& spec) const {
  const std::string status(nameOf(filmStatusOf(result.status)));
  if (result.written())
    return {{"status", status}, {"file", kFilmName},      {"frames", result.frames}, {"fps", fps},
            {"duration_s", duration}, {"view", spec.view}, {"width_px", spec.width}, {"height_px", spec.height},
            {"encode_wall_s", encodeWall}};
  return {{"status", status}, {"reason", result.message}};
}

FilmOutcome writeFilm(const model::Rig& rig, const std::vector<sim::RecordedConfiguration>& configurations, const scenario::VideoSpec& spec,
                      const std::string& folder, const std::atomic<bool>* interrupt, const std::string& ffmpeg,
                      const ProgressListener& onProgress) {
  const auto start = std::chrono::steady_clock::now();
  FilmOutcome outcome;
  outcome.fps = spec.fps;
  report::VideoEncoder encoder((std::filesystem::path(folder) / kFilmName).string(), spec.width, spec.height,
                               spec.fps, ffmpeg);
  // Without ffmpeg nothing is drawn: the frames would have nowhere to go.
  const int frames = configurations.empty() ? 0 : frameCount(1.0 / spec.fps, configurations.back().first);
  if (encoder.running())
    drawFrames(rig, configurations, 1.0 / spec.fps, spec.view, spec.width, spec.height,
               [&](int k, const render::Image& frame) {
                 if (onProgress) onProgress("film", k + 1, frames);
                 return encoder.addFrame(frame);
               },
               interrupt);
  outcome.result =
      encoder.running() && interrupted(interrupt) ? encoder.abort("interrupted by a signal") : encoder.finish();
  outcome.duration = static_cast<double>(outcome.result.frames) / spec.fps;
  outcome.encodeWall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

}  // namespace ridersim::pictures

#pragma once
// run.mp4: the film of a run (outputs.video), drawn from its recorded configurations by the snapshot
// renderer and encoded by ffmpeg (report/video_encoder.h). Without ffmpeg the run goes on and the
// outcome says the film was skipped.

#include <array>
#include <atomic>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/progress.h"
#include "core/named_enum.h"
#include "model/rig.h"
#include "report/video_encoder.h"
#include "sim/run_traces.h"
#include "scenario/scenario.h"

namespace ridersim::pictures {

/// The film's name in the run folder.
inline constexpr const char* kFilmName = "run.mp4";

/// What became of a film, as summary.json's pictures.video.status says it.
enum class FilmStatus {
  Written,      ///< run.mp4 is in the run folder
  Skipped,      ///< ffmpeg could not be started: no film, the run is complete
  Failed,       ///< ffmpeg failed; no file is left
  Interrupted,  ///< a signal stopped the drawing; no file is left
};

}  // namespace ridersim::pictures

namespace ridersim {

template <>
struct EnumNames<pictures::FilmStatus> {
  static constexpr std::array<std::pair<pictures::FilmStatus, std::string_view>, 4> table{
      {{pictures::FilmStatus::Written, "written"},
       {pictures::FilmStatus::Skipped, "skipped"},
       {pictures::FilmStatus::Failed, "failed"},
       {pictures::FilmStatus::Interrupted, "interrupted"}}};
};

}  // namespace ridersim

namespace ridersim::pictures {

/// The film's status from the encoder's result.
FilmStatus filmStatusOf(report::VideoResult::Status status);

/// What became of a film.
struct FilmOutcome {
  report::VideoResult result;
  int fps = 0;
  double duration = 0;  ///< of the film [s]: frames / fps (each frame is shown for 1/fps)
  double encodeWall = 0;  ///< drawing and encoding [wall s]
  /// For summary.json: {"status": "written", "file", "frames", "fps", "duration_s", ...} or
  /// {"status": "skipped" | "failed" | "interrupted", "reason"}.
  nlohmann::json summary(const scenario::VideoSpec& spec) const;
};

/// Draws and encodes `folder`/run.mp4: frames at t = 0, 1/fps, 2/fps, ... up to the last recorded time
/// (pictures/snapshots.h, frameCount). `ffmpeg` is a name looked up on PATH, or a path. Stops, without a
/// film, once `interrupt` (may be null) is set. Throws IoError only if the finished film cannot be
/// moved into place. `onProgress` is told ("film", frames drawn, frames) after each frame.
FilmOutcome writeFilm(const model::Rig& rig, const std::vector<sim::RecordedConfiguration>& configurations, const scenario::VideoSpec& spec,
                      const std::string& folder, const std::atomic<bool>* interrupt = nullptr,
                      const std::string& ffmpeg = "ffmpeg", const ProgressListener& onProgress = {});

}  // namespace ridersim::pictures

#pragma once
// The run's 3D replay in the browser (report.html, drawn with three.js by report/replay_page.h): what
// the OSMesa renderer draws, exported as data rather than as pixels. Each frame holds the pose of every
// shape the renderer places (render/scene_drawer.h: the model's own decorations, the same list a
// snapshot draws), the shapes their kinds and sizes (render/shape_description.h), and the ground the
// drawn surface of the renderer (render/ground_surface.h: grade, kerbs, friction zones) or, flat, its
// plane. Frames are the recorded configurations nearest to t = k / fps, as the film's.
//
// The JSON is compact: positions in millimetres and quaternion components times 10^4, as integers.

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/event_log.h"
#include "model/rig.h"
#include "sim/run_traces.h"

namespace ridersim::pictures {

/// Frames per second of the replay: smooth in a browser, and a tenth of the usual recording rate.
inline constexpr double kReplayFps = 30;

/// Most frames a replay holds: 5 minutes at kReplayFps, about 8 MB of poses in the page.
inline constexpr int kMaxReplayFrames = 9000;

/// The replay's frame rate for a run of `duration` [s]: kReplayFps, lowered for a run longer than
/// kMaxReplayFrames frames at that rate (an hour's run is replayed at 2.5 fps).
double replayFps(double duration);

/// The replay's scene: {"fps", "times" [s], "shapes": [{"kind", "size" | "from","to", "color", "opacity"}],
/// "poses": frames × shapes × [x, y, z (mm), qx, qy, qz, qw (×10^4)] flat, "ground", "style"}.
/// `configurations` must not be empty.
nlohmann::json replayScene(const model::Rig& rig, const std::vector<sim::RecordedConfiguration>& configurations,
                           double fps = kReplayFps);

/// A horizontal line drawn on a replay plot (a limit, a threshold).
struct ReplayLine {
  double value = 0;
  std::string label;
};

/// A curve of the replay's plots: a timeseries.csv column and how it is labelled.
struct ReplayCurve {
  std::string column;  ///< e.g. "pitch_deg"
  std::string title;   ///< e.g. "chassis pitch [deg]"
  std::vector<ReplayLine> lines;
};

/// The replay's time line: each curve's column of `timeseries` at the scene's frame times (the
/// nearest recorded row; a column the run did not record is left out), and the events of `log`:
/// {"curves": [{"title", "values", "lines": [{"value", "label"}]}], "events": [{"t", "name", "detail"}]}.
nlohmann::json replayTimeline(const sim::Table& timeseries, const std::vector<double>& times,
                              const std::vector<ReplayCurve>& curves, const control::EventLog& log);

}  // namespace ridersim::pictures

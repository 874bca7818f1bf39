#pragma once
// What writing a run's folder adds to its summary.json (outputs/write_run.h): the files written, the
// pictures drawn, a write that failed, declared once (core/fields.h) like the run's own results
// (sim/run_results.h). Every field that a run may not have is left out when empty, so that the
// written JSON merges into the run's summary (nlohmann's merge_patch) without removing anything.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/fields.h"

namespace ridersim::outputs {

/// The frames of a film drawn as PNG files (outputs.frames).
struct FramesResult {
  std::size_t count = 0;
  std::string files = "frames/frame-%05d.png";
  double every = 0;
  std::string view;
  template <class V>
  void fields(V& v) {
    v.integer({"count", "frames drawn"}, count);
    v.text({"files", "their file names, printf-style"}, files);
    v.number({"every_s", "the time between two frames"}, every);
    v.text({"view", "the camera view"}, view);
  }
};

/// The 3D replay in report.html (outputs.replay): its frames and shapes, and the size of its data.
struct ReplayResult {
  std::size_t frames = 0, shapes = 0;
  double fps = 0;
  std::size_t dataBytes = 0;
  template <class V>
  void fields(V& v) {
    v.integer({"frames", "frames of the replay"}, frames);
    v.number({"fps", "frames per simulated second"}, fps);
    v.integer({"shapes", "shapes posed in each frame"}, shapes);
    v.integer({"data_bytes", "its data in the page (JSON), without three.js"}, dataBytes);
  }
};

/// The pictures of a finished run, as report.html shows them.
struct PicturesResult {
  std::vector<std::string> plots, snapshots, notes;
  /// outputs.snapshots.at_events; empty (left out of summary.json) when none was asked for
  std::optional<std::vector<std::string>> eventSnapshots;
  std::optional<FramesResult> frames;       ///< empty: no frames asked for
  std::optional<nlohmann::json> video;      ///< pictures/film.h's summary of run.mp4; empty: none asked for
  std::optional<ReplayResult> replay;       ///< empty: switched off, or three.js missing (the notes say so)
  template <class V>
  void fields(V& v) {
    v.value({"plots", "the plots drawn"}, plots);
    v.value({"snapshots", "the snapshots taken"}, snapshots);
    v.value(fields::Info{"event_snapshots", "the snapshots taken at events"}.orAbsent(), eventSnapshots);
    v.optionalSection(fields::Info{"frames", "the film's frames as pictures"}.orAbsent(), frames);
    v.value(fields::Info{"video", "the film, or why there is none"}.orAbsent(), video);
    v.optionalSection(fields::Info{"replay", "the 3D replay in report.html"}.orAbsent(), replay);
    v.value({"notes", "what was not drawn, and why"}, notes);
  }
};

/// The first write that failed, named where the user looks for it (not in the staging folder).
struct IoErrorResult {
  std::string file, reason;
  template <class V>
  void fields(V& v) {
    v.text({"file", "the file that could not be written"}, file);
    v.text({"reason", "why"}, reason);
  }
};

/// The time the pictures took, beside the run's own performance figures.
struct WritingPerformance {
  std::optional<double> picturesWall;
  std::optional<double> replayWall;  ///< part of picturesWall
  template <class V>
  void fields(V& v) {
    v.optionalNumber(fields::Info{"pictures_wall_s", "drawing the pictures, wall time"}.orAbsent(), picturesWall);
    v.optionalNumber(fields::Info{"replay_wall_s", "of which exporting the 3D replay, wall time"}.orAbsent(), replayWall);
  }
};

struct WrittenOutputs {
  std::optional<std::vector<std::string>> files;  ///< empty: a write failed before the tables were all written
  std::optional<bool> partial;  ///< set (true) when a file is missing or a table is a ".part" file
  std::optional<PicturesResult> pictures;
  std::optional<IoErrorResult> ioError;
  /// driver.osim when written (outputs.opensim_model); kept out of `files`, whose list predates it.
  std::optional<std::string> openSimModel, openSimMotion;
  WritingPerformance performance;
  template <class V>
  void fields(V& v) {
    v.value(fields::Info{"outputs", "the tables written"}.orAbsent(), files);
    v.value(fields::Info{"partial_outputs", "some outputs are missing or incomplete"}.orAbsent(), partial);
    v.optionalSection(fields::Info{"pictures", "the pictures of a finished run"}.orAbsent(), pictures);
    v.optionalSection(fields::Info{"io_error", "the write that failed"}.orAbsent(), ioError);
    v.value(fields::Info{"opensim_model", "the run as an OpenSim 4 model (outputs/opensim_model.h)"}.orAbsent(),
            openSimModel);
    v.value(fields::Info{"opensim_motion", "every coordinate of that model over the run"}.orAbsent(), openSimMotion);
    v.section({"performance", "the run's performance"}, performance);
  }
};

}  // namespace ridersim::outputs

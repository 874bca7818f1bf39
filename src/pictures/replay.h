#pragma once
// Replaying a finished run: its model rebuilt from the scenario it was made with (summary.json's
// `scenario_file` and `overrides`), and the configurations it recorded (states.csv: time and every
// generalized coordinate q, with all digits), drawn again at chosen times and views. Nothing is
// simulated: a picture of time t shows the recorded configuration nearest to t, drawn by the same
// code as the run's own snapshots (pictures/snapshots.h), so the same request gives the same bytes.

#include <atomic>
#include <iosfwd>
#include <string>
#include <vector>

#include "pictures/snapshots.h"
#include "sim/model_builder.h"
#include "scenario/scenario.h"

namespace ridersim::pictures {

/// A finished run read back from its folder.
struct RecordedRun {
  std::string folder;
  scenario::Scenario scenario;   ///< as the run loaded it (file plus overrides)
  sim::BuiltModel model;    ///< rebuilt by buildModel(), the run's own model stage: same bodies, same q layout
  std::vector<sim::RecordedConfiguration> configurations;  ///< from states.csv, in time order, never empty

  double startTime() const { return configurations.front().first; }  ///< [s]
  double endTime() const { return configurations.back().first; }     ///< [s]
};

/// Reads the run in `folder`. Throws InputError (key "run") if the folder holds no finished run (no
/// summary.json, or no states.csv as after an interruption), if its scenario file cannot be read, or
/// if states.csv does not match the rebuilt model (the scenario or its files changed since the run).
RecordedRun loadRecordedRun(const std::string& folder);

/// The configurations of a states.csv read from `in` (named `path` in messages) for a model with `nq`
/// coordinates: the header "time_s" and one name per coordinate (model/body_names.h; any names, so that a
/// run of an older ridersim, "q0,q1,...", replays too), then rows of finite numbers, lines ending in LF, times
/// increasing from 0. Anything else throws InputError naming the file and the line.
std::vector<sim::RecordedConfiguration> parseStates(std::istream& in, const std::string& path, int nq);

/// One picture drawn from a recorded run.
struct ReplayPicture {
  SnapshotRequest request;
  double recordedTime = 0;  ///< time of the configuration drawn [s]
  std::string file;         ///< where it was written
};

/// Where replayed pictures go and how large they are.
struct ReplayOutput {
  /// A folder (created if needed; files named like snapshots, "<view>-t<time>.png") or, for a single
  /// request, a file name ending in ".png".
  std::string path;
  int width = 1280, height = 720;  ///< [px]
};

/// Checks every request and the output before drawing anything, then draws and writes each picture
/// (atomically: never a half-written PNG). Throws InputError for a time outside the run (key
/// "--time", naming the run's range), an unknown view ("--view", listing the known ones), a size the
/// renderer refuses, or an output that cannot be written ("--out"). Stops before the next picture once
/// `interrupt` (may be null) is set: the pictures returned are those written.
std::vector<ReplayPicture> renderRecordedRun(const RecordedRun& run, const std::vector<SnapshotRequest>& requests,
                                             const ReplayOutput& output, const std::atomic<bool>* interrupt = nullptr);

}  // namespace ridersim::pictures

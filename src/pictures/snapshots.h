#pragma once
// Offscreen snapshots of recorded configurations of a run: snapshots/<view>-t<time>.png.

#include <atomic>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/run_event_kind.h"
#include "core/simbody.h"
#include "model/rig.h"
#include "pictures/ground_field.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/renderer.h"
#include "sim/run_traces.h"

namespace ridersim::pictures {

struct SnapshotRequest {
  SnapshotRequest() = default;
  SnapshotRequest(double time_, std::string view_, std::string event_ = {})
      : time(time_), view(std::move(view_)), event(std::move(event_)) {}

  double time = 0;   ///< [s]; the nearest recorded configuration is drawn (at an event: see below)
  std::string view;  ///< a render/camera.h view name
  /// The event's name (events.csv's) for a snapshot at an event, drawn from the first recorded
  /// configuration at or after `time`; empty for a snapshot at a time.
  std::string event;
};

/// The requests of a scenario: each listed time and every `every` seconds, in every view, plus one
/// at each extra time (e.g. safety events).
std::vector<SnapshotRequest> snapshotRequests(const std::vector<double>& times, double every, double duration,
                                              const std::vector<std::string>& views,
                                              const std::vector<double>& extraTimes);


/// The requests at events: one per logged event (time, kind) whose kind is in `kinds`, in every view,
/// in log order; events that give the same file name (same kind within 0.01 s) give one picture.
std::vector<SnapshotRequest> eventSnapshotRequests(const std::vector<std::pair<double, RunEventKind>>& events,
                                                   const std::vector<RunEventKind>& kinds,
                                                   const std::vector<std::string>& views);

/// The configuration a request draws: the nearest to its time, or for an event the first at or after
/// it (the last if the run ended before).
const sim::RecordedConfiguration& configurationFor(const std::vector<sim::RecordedConfiguration>& configurations,
                                                   const SnapshotRequest& request);

/// The configuration in `configurations` (not empty) whose time is nearest to `time` [s].
const sim::RecordedConfiguration& nearestConfiguration(const std::vector<sim::RecordedConfiguration>& configurations,
                                                  double time);

/// The camera of a snapshot in `state` (realized to Stage::Position): view `view` aimed above the
/// chassis origin and, for "follow", turning with the chassis' heading. Throws InputError for an
/// unknown view.
render::CameraSpec snapshotCamera(const model::Rig& rig, const SimTK::State& state, const std::string& view);

/// The picture of `configuration` in view `view`, on the rig's ground (drawn from `ground`, a cache of
/// that ground's surface; a fresh one if null). `state` is a state of rig's system, used as a scratch
/// copy (its time and q are overwritten).
render::Image renderConfiguration(render::Renderer& renderer, const model::Rig& rig, const sim::RecordedConfiguration& configuration,
                                  const std::string& view, SimTK::State& state, GroundSurfaceCache* ground = nullptr);

/// The file name of a snapshot: "<view>-t<time>.png", or "<view>-<event>-t<time>.png" at an event, the
/// time [s] (the event's) with two decimals.
std::string snapshotFileName(const SnapshotRequest& request);

/// Draws the requests from `configurations` (time, q), sorted by time, into `folder`/snapshots.
/// Returns the files written, relative to `folder`, in the requests' order; stops before the next
/// picture once `interrupt` (may be null) is set, or at the first configuration no camera can frame
/// (a diverged state): fewer files than requests.
std::vector<std::string> takeSnapshots(const model::Rig& rig, const std::vector<sim::RecordedConfiguration>& configurations,
                                       const std::vector<SnapshotRequest>& requests, int width, int height,
                                       const std::string& folder, const std::atomic<bool>* interrupt = nullptr);

/// The number of frames of a film, one every `every` seconds [s] from 0 to `end` [s], both ends
/// included: floor(end / every) + 1 (0 if `every` is not positive).
int frameCount(double every, double end);

/// Draws the frames of a film, one every `every` seconds [s] from 0 to the last recorded time (see
/// frameCount), each of the nearest recorded configuration in view `view`, and hands frame k (at
/// k·every) to `onFrame`. Stops early when `onFrame` returns false or `interrupt` (may be null) is
/// set; returns the number of frames `onFrame` accepted.
int drawFrames(const model::Rig& rig, const std::vector<sim::RecordedConfiguration>& configurations, double every,
               const std::string& view, int width, int height,
               const std::function<bool(int, const render::Image&)>& onFrame,
               const std::atomic<bool>* interrupt = nullptr);

/// A frame sequence for a film: one picture every `every` seconds [s] from 0 to the last recorded
/// time, each of the nearest recorded configuration in view `view`, written as
/// `folder`/frames/frame-00000.png, frame-00001.png, ... (numbered as video encoders' image-sequence
/// readers expect). Returns the files written, relative to `folder`; stops before the next frame once
/// `interrupt` (may be null) is set.
std::vector<std::string> takeFrames(const model::Rig& rig, const std::vector<sim::RecordedConfiguration>& configurations,
                                    double every, const std::string& view, int width, int height,
                                    const std::string& folder, const std::atomic<bool>* interrupt = nullptr);

}  // namespace ridersim::pictures

#pragma once
// Offscreen snapshots of recorded configurations of a run: snapshots/<view>-t<time>.png.

#include <string>
#include <utility>
#include <vector>

#include "core/simbody.h"
#include "model/rig.h"

namespace ridersim {

struct SnapshotRequest {
  double time = 0;   ///< [s]; the nearest recorded configuration is drawn
  std::string view;  ///< a render/camera.h view name
};

/// Throws InputError naming `key` for an unknown view (checked before a run starts).
void validateViews(const std::vector<std::string>& views, const std::string& key);

/// The requests of a scenario: each listed time and every `every` seconds, in every view, plus one
/// at each extra time (e.g. safety events).
std::vector<SnapshotRequest> snapshotRequests(const std::vector<double>& times, double every, double duration,
                                              const std::vector<std::string>& views,
                                              const std::vector<double>& extraTimes);

/// Draws the requests from `configurations` (time, q), sorted by time, into `folder`/snapshots.
/// Returns the files written, relative to `folder`.
std::vector<std::string> takeSnapshots(const Rig& rig, const std::vector<std::pair<double, SimTK::Vector>>& configurations,
                                       const std::vector<SnapshotRequest>& requests, int width, int height,
                                       const std::string& folder);

}  // namespace ridersim

#include "pictures/snapshots.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "core/interrupt.h"
#include "render/png_io.h"

namespace ridersim::pictures {

namespace {

/// Where the cameras look: above the axle, about the height of the driver's hips [m].
constexpr double kTargetAboveAxle = 0.6;
/// Camera distance that frames a standing driver on the vehicle [m].
constexpr double kCameraDistance = 3.6;

}  // namespace

std::vector<SnapshotRequest> snapshotRequests(const std::vector<double>& times, double every, double duration,
                                              const std::vector<std::string>& views,
                                              const std::vector<double>& extraTimes) {
  std::vector<double> all = times;
  if (every > 0)
    for (int k = 0; k * every <= duration + 1e-9; ++k) all.push_back(k * every);
  all.insert(all.end(), extraTimes.begin(), extraTimes.end());
  std::sort(all.begin(), all.end());
  // Times that give the same file name (the time to 0.01 s) would overwrite each other: the first is
  // kept. The scenario's own times are refused when they collide (scenario_loader.cpp); this catches an
  // event's snapshot next to a scheduled one.
  const auto sameName = [](double a, double b) {
    return std::abs(a - b) < 1e-9 || snapshotFileName({a, ""}) == snapshotFileName({b, ""});
  };
  all.erase(std::unique(all.begin(), all.end(), sameName), all.end());
  std::vector<SnapshotRequest> out;
  for (double t : all)
    for (const std::string& v : views) out.push_back({t, v});
  return out;
}

std::vector<SnapshotRequest> eventSnapshotRequests(const std::vector<std::pair<double, RunEventKind>>& events,
                                                   const std::vector<RunEventKind>& kinds,
                                                   const std::vector<std::string>& views) {
  std::vector<SnapshotRequest> out;
  for (const auto& [time, kind] : events) {
    if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end()) continue;
    for (const std::string& view : views) {
      SnapshotRequest r{time, view, std::string(nameOf(kind))};
      const bool taken = std::any_of(out.begin(), out.end(), [&](const SnapshotRequest& o) {
        return snapshotFileName(o) == snapshotFileName(r);
      });
      if (!taken) out.push_back(std::move(r));
    }
  }
  return out;
}

const sim::RecordedConfiguration& configurationFor(const std::vector<sim::RecordedConfiguration>& configurations,
                                                   const SnapshotRequest& request) {
  if (request.event.empty()) return nearestConfiguration(configurations, request.time);
  // Recorded samples are in time order; an event is logged at a controller sample, which need not be
  // a recorded one: the first sample at or after it shows what the event did, never what led to it.
  const auto after = std::lower_bound(configurations.begin(), configurations.end(), request.time - 1e-9,
                                      [](const sim::RecordedConfiguration& c, double t) { return c.first < t; });
  return after == configurations.end() ? configurations.back() : *after;
}

const sim::RecordedConfiguration& nearestConfiguration(const std::vector<sim::RecordedConfiguration>& configurations,
                                                  double time) {
  return *std::min_element(configurations.begin(), configurations.end(), [&](const auto& a, const auto& b) {
    return std::abs(a.first - time) < std::abs(b.first - time);
  });
}

render::CameraSpec snapshotCamera(const model::Rig& rig, const SimTK::State& state, const std::string& view) {
  const SimTK::MobilizedBody& chassis = rig.vehicle().chassis();
  const SimTK::Vec3 target = chassis.getBodyOriginLocation(state) + SimTK::Vec3(0, kTargetAboveAxle, 0);
  render::ViewOptions options;
  options.distance = kCameraDistance;
  options.heading = render::headingOf(chassis.getBodyRotation(state));
  return render::cameraForView(view, target, options);
}

render::Image renderConfiguration(render::Renderer& renderer, const model::Rig& rig, const sim::RecordedConfiguration& configuration,
                                  const std::string& view, SimTK::State& state, GroundSurfaceCache* ground) {
  const SimTK::MultibodySystem& system = rig.system();
  state.setTime(configuration.first);
  state.updQ() = configuration.second;
  system.realize(state, SimTK::Stage::Position);
  // Flat ground is drawn as the plane it is; any other as the surface the tires meet.
  const render::CameraSpec camera = snapshotCamera(rig, state, view);
  if (rig.vehicle().ground().flat()) return renderer.render(system, state, camera);
  std::optional<GroundSurfaceCache> own;
  if (!ground) ground = &own.emplace(rig.vehicle().ground());
  const render::RenderStyle style;
  return renderer.render(system, state, camera, style, ground->surfaceFor(camera, style));
}

std::string snapshotFileName(const SnapshotRequest& request) {
  if (!request.event.empty()) return fmt::format("{}-{}-t{:.2f}.png", request.view, request.event, request.time);
  return fmt::format("{}-t{:.2f}.png", request.view, request.time);
}

std::vector<std::string> takeSnapshots(const model::Rig& rig, const std::vector<sim::RecordedConfiguration>& configurations,
                                       const std::vector<SnapshotRequest>& requests, int width, int height,
                                       const std::string& folder, const std::atomic<bool>* interrupt) {
  std::vector<std::string> files;
  if (requests.empty() || configurations.empty()) return files;
  std::filesystem::create_directories(std::filesystem::path(folder) / "snapshots");
  render::Renderer renderer(width, height);
  SimTK::State state = rig.system().getDefaultState();
  GroundSurfaceCache ground(rig.vehicle().ground());
  for (const SnapshotRequest& r : requests) {
    if (interrupted(interrupt)) break;
    std::optional<render::Image> image;
    try {
      image = renderConfiguration(renderer, rig, configurationFor(configurations, r), r.view, state, &ground);
    } catch (const InputError&) {
      // No camera can frame this configuration (a diverged run's chassis so far away that the eye
      // rounds onto its target): this and the later pictures are left out, the caller says so.
      break;
    }
    const std::string name = "snapshots/" + snapshotFileName(r);
    render::writePng(*image, (std::filesystem::path(folder) / name).string());
    files.push_back(name);
  }
  return files;
}

int frameCount(double every, double end) {
  // The tolerance keeps a last frame that falls on the end but is a rounding error past it.
  return every > 0 ? static_cast<int>(std::floor(end / every + 1e-9)) + 1 : 0;
}

int drawFrames(const model::Rig& rig, const std::vector<sim::RecordedConfiguration>& configurations, double every,
               const std::string& view, int width, int height,
               const std::function<bool(int, const render::Image&)>& onFrame, const std::atomic<bool>* interrupt) {
  if (configurations.empty()) return 0;
  const int count = frameCount(every, configurations.back().first);
  render::Renderer renderer(width, height);
  SimTK::State state = rig.system().getDefaultState();
  GroundSurfaceCache ground(rig.vehicle().ground());
  int k = 0;
  for (; k < count && !interrupted(interrupt); ++k) {
    const render::Image image =
        renderConfiguration(renderer, rig, nearestConfiguration(configurations, k * every), view, state, &ground);
    if (!onFrame(k, image)) break;
  }
  return k;
}

std::vector<std::string> takeFrames(const model::Rig& rig, const std::vector<sim::RecordedConfiguration>& configurations,
                                    double every, const std::string& view, int width, int height,
                                    const std::string& folder, const std::atomic<bool>* interrupt) {
  std::vector<std::string> files;
  if (every <= 0 || configurations.empty()) return files;
  std::filesystem::create_directories(std::filesystem::path(folder) / "frames");
  drawFrames(rig, configurations, every, view, width, height, [&](int k, const render::Image& image) {
    const std::string name = fmt::format("frames/frame-{:05d}.png", k);
    render::writePng(image, (std::filesystem::path(folder) / name).string());
    files.push_back(name);
    return true;
  }, interrupt);
  return files;
}

}  // namespace ridersim::pictures

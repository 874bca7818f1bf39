#include "pictures/browser_replay.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "pictures/ground_field.h"
#include "pictures/snapshots.h"
#include "render/camera.h"
#include "render/ground_surface.h"
#include "render/render_style.h"
#include "render/scene_drawer.h"
#include "render/shape_description.h"

namespace ridersim::pictures {

namespace {

using nlohmann::json;
using Kind = render::ShapeDescription::Kind;

/// Fixed-point scales of the exported numbers: millimetres for lengths (a pose within 0.5 mm) and 10^-4
/// for unit-quaternion components (within 0.01°), both far below a pixel of a browser view.
constexpr double kPerMetre = 1000;
constexpr double kPerUnit = 10000;
/// Ground beyond the ridden path drawn on every side [m]: what lies just ahead (a kerb at 4 m) shows.
constexpr double kGroundMargin = 5;

long fixed(double value, double scale) { return std::lround(value * scale); }

json vec(const SimTK::Vec3& v, int digits = 4) {
  const double f = std::pow(10.0, digits);
  return json::array({std::round(v[0] * f) / f, std::round(v[1] * f) / f, std::round(v[2] * f) / f});
}

const char* kindName(Kind kind) {
  switch (kind) {
    case Kind::Box: return "box";
    case Kind::Cylinder: return "cylinder";
    case Kind::Ellipsoid: return "ellipsoid";
    case Kind::Line: return "line";
    case Kind::Other: break;
  }
  return "other";
}

json shapeJson(const render::PlacedGeometry& item) {
  const render::ShapeDescription shape = render::describeShape(item);
  json out = {{"kind", kindName(shape.kind)}, {"color", vec(item.color, 3)}, {"opacity", item.opacity}};
  if (shape.kind == Kind::Line) {
    out["from"] = vec(shape.from);
    out["to"] = vec(shape.to);
    out["width_px"] = item.lineWidth;
  } else {
    out["size"] = vec(shape.size);
  }
  return out;
}

void appendPose(const SimTK::Transform& X_GD, json& poses) {
  const SimTK::Vec3& p = X_GD.p();
  const SimTK::Quaternion q = X_GD.R().convertRotationToQuaternion();  // (w, x, y, z)
  for (int k = 0; k < 3; ++k) poses.push_back(fixed(p[k], kPerMetre));
  for (int k : {1, 2, 3, 0}) poses.push_back(fixed(q[k], kPerUnit));  // three.js order: x, y, z, w
}

json rgb(const SimTK::Vec3& c) { return vec(c, 3); }

json styleJson(const render::RenderStyle& style) {
  json zones = json::array();
  for (const SimTK::Vec3& c : style.zoneColors) zones.push_back(rgb(c));
  return {{"background", rgb(style.background)}, {"ground", rgb(style.groundColor)},
          {"grid", rgb(style.gridColor)},        {"major_grid", rgb(style.majorGridColor)},
          {"edge", rgb(style.edgeColor)},        {"grid_spacing_m", style.gridSpacing},
          {"major_grid_every", style.majorGridEvery}, {"light_direction", vec(style.lightDirection, 3)},
          {"zones", zones}};
}

void appendPoints(const std::vector<SimTK::Vec3>& points, json& out) {
  for (const SimTK::Vec3& p : points)
    for (int k = 0; k < 3; ++k) out.push_back(fixed(p[k], kPerMetre));
}

/// The ground: flat, its plane and grid (drawn by the page); else the renderer's surface over the
/// ridden path and a margin, in the renderer's colours.
json groundJson(const model::Rig& rig, const SimTK::Vec3& low, const SimTK::Vec3& high, render::RenderStyle style) {
  const SimTK::Vec3 centre = (low + high) / 2;
  const double reach = std::max(high[0] - low[0], high[2] - low[2]) / 2 + kGroundMargin;
  json ground = {{"flat", rig.vehicle().ground().flat()}, {"height_m", style.groundHeight},
                 {"centre_m", json::array({centre[0], centre[2]})}, {"reach_m", reach}};
  if (rig.vehicle().ground().flat()) return ground;
  style.depthCue = false;  // the square is then exactly `reach` around the centre
  style.groundHalfSize = reach;
  render::CameraSpec camera;
  camera.target = {centre[0], 0, centre[2]};
  camera.eye = camera.target + SimTK::Vec3(0, 1, 5);
  const render::GroundSurface surface = render::buildGroundSurface(surfaceFieldOf(rig.vehicle().ground()), camera, style);
  json positions = json::array(), colors = json::array(), minor = json::array(), major = json::array(),
       edges = json::array();
  for (float v : surface.positions) positions.push_back(fixed(v, kPerMetre));
  for (float c : surface.colors) colors.push_back(std::lround(c * 255));
  appendPoints(surface.minorLines, minor);
  appendPoints(surface.majorLines, major);
  appendPoints(surface.edgeLines, edges);
  ground["positions_mm"] = positions;
  ground["colors_255"] = colors;
  ground["minor_lines_mm"] = minor;
  ground["major_lines_mm"] = major;
  ground["edge_lines_mm"] = edges;
  return ground;
}

}  // namespace

double replayFps(double duration) {
  return std::min(kReplayFps, (kMaxReplayFrames - 1) / std::max(duration, 1e-9));
}

json replayScene(const model::Rig& rig, const std::vector<sim::RecordedConfiguration>& configurations, double fps) {
  const SimTK::MultibodySystem& system = rig.system();
  SimTK::State state = system.getDefaultState();
  const render::RenderStyle style;
  const int count = frameCount(1 / fps, configurations.back().first);
  json times = json::array(), shapes = json::array(), poses = json::array();
  std::vector<bool> drawn;  // per placed geometry: a kind the page draws
  SimTK::Vec3 low(std::numeric_limits<double>::infinity()), high(-std::numeric_limits<double>::infinity());
  for (int k = 0; k < count; ++k) {
    const sim::RecordedConfiguration& c = nearestConfiguration(configurations, k / fps);
    state.setTime(c.first);
    state.updQ() = c.second;
    system.realize(state, SimTK::Stage::Position);
    const std::vector<render::PlacedGeometry> placed = render::placeSystemGeometry(system, state, style, 1);
    if (k == 0)
      for (const render::PlacedGeometry& item : placed) {
        drawn.push_back(render::describeShape(item).kind != Kind::Other);
        if (drawn.back()) shapes.push_back(shapeJson(item));
      }
    // The list is the model's decorations, the same at every configuration; should it ever change
    // length, a shape keeps its last pose rather than taking another's.
    const std::size_t before = poses.size();
    for (std::size_t i = 0, n = 0; i < drawn.size(); ++i) {
      if (!drawn[i]) continue;
      if (placed.size() == drawn.size()) {
        appendPose(placed[i].X_GD, poses);
      } else {
        for (int j = 0; j < 7; ++j) poses.push_back(poses[before - 7 * shapes.size() + 7 * n + j]);
      }
      ++n;
    }
    const SimTK::Vec3 at = rig.vehicle().chassis().getBodyOriginLocation(state);
    for (int j = 0; j < 3; ++j) low[j] = std::min(low[j], at[j]), high[j] = std::max(high[j], at[j]);
    times.push_back(std::round(k / fps * 1e4) / 1e4);
  }
  return {{"fps", fps}, {"times", times}, {"shapes", shapes}, {"poses", poses},
          {"ground", groundJson(rig, low, high, style)}, {"style", styleJson(style)}};
}

json replayTimeline(const sim::Table& timeseries, const std::vector<double>& times, const std::vector<ReplayCurve>& curves,
                    const control::EventLog& log) {
  const auto column = [&](const std::string& name) {
    const auto it = std::find(timeseries.columns.begin(), timeseries.columns.end(), name);
    return it == timeseries.columns.end() ? -1 : static_cast<int>(it - timeseries.columns.begin());
  };
  json out = {{"curves", json::array()}, {"events", json::array()}};
  const int time = column("time_s");
  if (time >= 0 && !timeseries.rows.empty())
    for (const ReplayCurve& curve : curves) {
      const int c = column(curve.column);
      if (c < 0) continue;
      json values = json::array();
      std::size_t row = 0;  // rows and times both increase: one pass
      for (double t : times) {
        while (row + 1 < timeseries.rows.size() &&
               std::abs(timeseries.rows[row + 1][time] - t) <= std::abs(timeseries.rows[row][time] - t))
          ++row;
        values.push_back(std::round(timeseries.rows[row][c] * 1e4) / 1e4);
      }
      json lines = json::array();
      for (const ReplayLine& l : curve.lines) lines.push_back({{"value", l.value}, {"label", l.label}});
      out["curves"].push_back({{"title", curve.title}, {"values", values}, {"lines", lines}});
    }
  for (const control::RunEvent& e : log.events())
    out["events"].push_back({{"t", e.time}, {"name", std::string(nameOf(e.kind))}, {"detail", e.detail}});
  return out;
}

}  // namespace ridersim::pictures

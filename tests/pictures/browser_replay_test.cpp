// The 3D replay's data (pictures/browser_replay.h): a frame every 1/30 s, the shapes the renderer
// draws (each driver segment, the chassis boxes, the wheels at their radius), poses that follow the
// bodies (a wheel's centre one radius above flat ground, moving as far as the run went), a kerb's
// ground exported at its height, the time line's curves sampled at the frame times, and a run with
// outputs.replay off writes no replay.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/paths.h"
#include "outputs/single_run.h"
#include "pictures/browser_replay.h"
#include "pictures/replay.h"
#include "pictures/snapshots.h"
#include "scenario/scenario_loader.h"
#include "sim/sim_test_support.h"

namespace ridersim {
namespace {

namespace fs = std::filesystem;

pictures::RecordedRun recordedRun(const std::string& file, const std::string& name,
                                  std::vector<scenario::ScenarioOverride> overrides) {
  overrides.push_back({"outputs.plots", "false"});
  const scenario::Scenario sc = scenario::loadScenario(dataPath(file), overrides).scenario;
  outputs::RunOptions options;
  options.outputFolder = test::freshFolder(name);
  outputs::runScenario(sc, options);
  return pictures::loadRecordedRun(options.outputFolder);
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Position [m] of shape `i` in frame `k` of a scene.
SimTK::Vec3 position(const nlohmann::json& scene, int k, int i) {
  const nlohmann::json& p = scene["poses"];
  const std::size_t j = 7 * (k * scene["shapes"].size() + i);
  return SimTK::Vec3(p[j].get<double>(), p[j + 1].get<double>(), p[j + 2].get<double>()) / 1000;
}

TEST(BrowserReplay, ShapesAndPosesAreTheRenderersAndFollowTheWheels) {
  const pictures::RecordedRun run = recordedRun("scenarios/B-setpoint-moving-driver.yaml", "replay_b", {{"duration_s", "2"}});
  const model::Rig& rig = *run.model.rig;
  const nlohmann::json scene = pictures::replayScene(rig, run.configurations);
  const int frames = static_cast<int>(scene["times"].size());
  EXPECT_EQ(frames, pictures::frameCount(1 / pictures::kReplayFps, run.endTime()));
  EXPECT_EQ(frames, 61);  // 0 to 2 s at 30 fps, both ends
  const std::size_t shapes = scene["shapes"].size();
  EXPECT_EQ(scene["poses"].size(), 7 * shapes * frames);

  const double radius = rig.vehicle().spec().wheel.radius;
  std::vector<int> wheels;
  int ellipsoids = 0, boxes = 0, lines = 0;
  for (std::size_t i = 0; i < shapes; ++i) {
    const std::string kind = scene["shapes"][i]["kind"];
    ellipsoids += kind == "ellipsoid";
    boxes += kind == "box";
    lines += kind == "line";
    if (kind == "cylinder" && std::abs(scene["shapes"][i]["size"][0].get<double>() - radius) < 1e-4) wheels.push_back(i);
  }
  EXPECT_EQ(wheels.size(), 2u) << scene["shapes"].dump();
  EXPECT_GE(ellipsoids, 14) << "one per driver segment";
  EXPECT_GE(boxes, 4) << "platform, base, a spoke per wheel";
  EXPECT_EQ(lines, 2) << "the handlebar's column and bar";

  SimTK::State state = rig.system().getDefaultState();
  for (int k : {0, frames - 1}) {
    const sim::RecordedConfiguration& c = pictures::nearestConfiguration(run.configurations, k / pictures::kReplayFps);
    state.updQ() = c.second;
    rig.system().realize(state, SimTK::Stage::Position);
    for (int i : wheels) {
      const SimTK::Vec3 centre = position(scene, k, i);
      EXPECT_NEAR(centre[1], radius, 5e-3) << "a wheel on flat ground stands one radius above it, less a tyre deflection of millimetres";
      const double left = (centre - rig.vehicle().wheel(Side::Left).getBodyOriginLocation(state)).norm();
      const double right = (centre - rig.vehicle().wheel(Side::Right).getBodyOriginLocation(state)).norm();
      EXPECT_LT(std::min(left, right), 1e-3) << "frame " << k << ": a wheel cylinder is centred on a wheel";
    }
  }
  EXPECT_GT(position(scene, frames - 1, wheels[0])[0] - position(scene, 0, wheels[0])[0], 0.05)
      << "B rolls forward in its first 2 s";
  EXPECT_TRUE(scene["ground"]["flat"].get<bool>());
  fs::remove_all(run.folder);
}

TEST(BrowserReplay, AKerbIsExportedAtItsHeightAndTheTimelineAtTheFrameTimes) {
  const pictures::RecordedRun run = recordedRun("scenarios/G-kerb-3cm.yaml", "replay_g", {{"duration_s", "1"}});
  const nlohmann::json scene = pictures::replayScene(*run.model.rig, run.configurations);
  const nlohmann::json& ground = scene["ground"];
  ASSERT_FALSE(ground["flat"].get<bool>());
  const double kerb = run.model.rig->vehicle().ground().spec().features.at(0).height;
  double top = -1e9;
  for (std::size_t v = 1; v < ground["positions_mm"].size(); v += 3) top = std::max(top, ground["positions_mm"][v].get<double>() / 1000);
  EXPECT_NEAR(top, kerb, 1e-3) << "the highest ground drawn is the kerb's top";
  EXPECT_FALSE(ground["edge_lines_mm"].empty()) << "the kerb's edge is outlined";
  EXPECT_EQ(ground["positions_mm"].size(), ground["colors_255"].size());

  sim::Table table{{"time_s", "pitch_deg"}, {{0.0, 1.0}, {0.02, 2.0}, {0.04, 3.0}}};
  control::EventLog log;
  log.add(0.03, RunEventKind::Stopped, 0, "at rest");
  const nlohmann::json timeline = pictures::replayTimeline(table, {0.0, 1.0 / 30, 2.0 / 30},
                                                           {{"pitch_deg", "pitch [deg]", {{20, "+20°"}}}, {"absent", "x", {}}}, log);
  ASSERT_EQ(timeline["curves"].size(), 1u) << "a column the run did not record is left out";
  EXPECT_EQ(timeline["curves"][0]["values"], nlohmann::json::array({1.0, 3.0, 3.0})) << "the nearest row";
  EXPECT_EQ(timeline["curves"][0]["lines"][0]["value"], 20);
  EXPECT_EQ(timeline["events"][0]["name"], "stopped");
  fs::remove_all(run.folder);
}

TEST(BrowserReplay, ALongRunIsReplayedAtALowerRateWithinTheFrameLimit) {
  EXPECT_EQ(pictures::replayFps(18), pictures::kReplayFps);
  EXPECT_EQ(pictures::frameCount(1 / pictures::replayFps(299.9), 299.9), 8998);
  EXPECT_NEAR(pictures::replayFps(3600), 2.5, 1e-3);
  EXPECT_LE(pictures::frameCount(1 / pictures::replayFps(3600), 3600), pictures::kMaxReplayFrames);
}

TEST(BrowserReplay, TheReportCarriesTheReplayUnlessItIsSwitchedOff) {
  for (const bool on : {true, false}) {
    const std::string folder = test::freshFolder(on ? "replay_on" : "replay_off");
    const scenario::Scenario sc = scenario::loadScenario(
        dataPath("scenarios/A-setpoint-still-driver.yaml"),
        {{"duration_s", "0.5"}, {"outputs.plots", "false"}, {"outputs.replay", on ? "true" : "false"}}).scenario;
    outputs::RunOptions options;
    options.outputFolder = folder;
    const outputs::RunResult result = outputs::runScenario(sc, options);
    const std::string html = readFile(folder + "/report.html");
    const bool threeJs = fs::exists("/usr/share/javascript/three/three.min.js");
    const bool shown = html.find("<section id=\"replay\">") != std::string::npos;
    EXPECT_EQ(shown, on && threeJs);
    EXPECT_EQ(result.summary["pictures"].contains("replay"), on && threeJs);
    if (shown) EXPECT_EQ(result.summary["pictures"]["replay"]["frames"], 16);
    fs::remove_all(folder);
  }
}

}  // namespace
}  // namespace ridersim

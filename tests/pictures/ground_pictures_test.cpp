// Pictures of runs on shaped ground (pictures/ground_field.h, render/ground_surface.h): the tires'
// contact points lie on the surface the renderer draws (scenario F's slope, scenario G's kerb), G's
// snapshot shows the kerb where it is projected, and snapshots at events appear in the run folder, the
// summary and the report.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/paths.h"
#include "ground/ground_profile.h"
#include "outputs/single_run.h"
#include "pictures/ground_field.h"
#include "pictures/replay.h"
#include "pictures/snapshots.h"
#include "render/png_io.h"
#include "render/renderer.h"
#include "scenario/scenario_loader.h"
#include "sim/sim_test_support.h"

namespace ridersim {
namespace {

namespace fs = std::filesystem;

/// Runs `file` with `overrides` into a fresh folder and reads it back.
pictures::RecordedRun runInto(const std::string& file, const std::string& name,
                              const std::vector<scenario::ScenarioOverride>& overrides, nlohmann::json& summary) {
  const scenario::Scenario sc = scenario::loadScenario(dataPath(file), overrides).scenario;
  outputs::RunOptions options;
  options.outputFolder = test::freshFolder(name);
  const outputs::RunResult result = outputs::runScenario(sc, options);
  summary = result.summary;
  return pictures::loadRecordedRun(options.outputFolder);
}

/// `state` set to `c` (speeds zero: the contact point depends on the configuration) and realized.
void setConfiguration(const model::Rig& rig, const sim::RecordedConfiguration& c, SimTK::State& state) {
  state.setTime(c.first);
  state.updQ() = c.second;
  state.updU() = 0;
  rig.system().realize(state, SimTK::Stage::Velocity);
}

/// The surface the side snapshot of `c` draws.
render::GroundSurface drawnSurface(const model::Rig& rig, const sim::RecordedConfiguration& c) {
  SimTK::State state = rig.system().getDefaultState();
  setConfiguration(rig, c, state);
  return render::buildGroundSurface(pictures::surfaceFieldOf(rig.vehicle().ground()),
                                    pictures::snapshotCamera(rig, state, "side"), render::RenderStyle{});
}

TEST(GroundPictures, ScenarioFWheelsStandOnTheDrawnSlope) {
  nlohmann::json summary;
  const pictures::RecordedRun run = runInto("scenarios/F-slope-up-down.yaml", "pictures_f",
                                            {{"duration_s", "8.2"}, {"outputs.plots", "false"}}, summary);
  const model::Rig& rig = *run.model.rig;
  const sim::RecordedConfiguration& c = pictures::nearestConfiguration(run.configurations, 8.0);  // the snapshot's
  const render::GroundSurface surface = drawnSurface(rig, c);
  SimTK::State state = rig.system().getDefaultState();
  setConfiguration(rig, c, state);
  for (Side side : {Side::Left, Side::Right}) {
    const vehicle::TireContact contact = rig.vehicle().tire(side).contact(state);
    ASSERT_TRUE(contact.touching);
    const double drawn = *render::drawnHeightAt(surface, contact.point[0], contact.point[2]);
    std::cout << "F at " << c.first << " s: contact at x = " << contact.point[0] << " m, y = " << contact.point[1]
              << " m; drawn surface " << drawn << " m\n";
    EXPECT_GT(contact.point[1], 0.3) << "on the grade: the level plane would be far below the wheels";
    EXPECT_NEAR(drawn, contact.point[1], 0.01);
  }
  fs::remove_all(run.folder);
}

TEST(GroundPictures, ScenarioGContactsOnTheDrawnKerbTheKerbShowsAndEventsHaveSnapshots) {
  nlohmann::json summary;
  const pictures::RecordedRun run = runInto(
      "scenarios/G-kerb-3cm.yaml", "pictures_g",
      {{"outputs.plots", "false"},
       {"outputs.snapshots", "{times_s: [3.4], views: [side], at_events: [safety_trigger_platform_force_relative, "
                             "pitch_limit_shutdown, fell]}"}},
      summary);
  const model::Rig& rig = *run.model.rig;
  const double kerbX = rig.vehicle().ground().spec().features.at(0).x, kerbH = rig.vehicle().ground().spec().features.at(0).height;

  // Every smooth-ground contact (not enveloping the corner) of the run against the drawn surface.
  const render::GroundSurface surface = drawnSurface(rig, pictures::nearestConfiguration(run.configurations, 3.4));
  SimTK::State state = rig.system().getDefaultState();
  int onTop = 0, checked = 0;
  double worst = 0;
  for (const sim::RecordedConfiguration& c : run.configurations) {
    setConfiguration(rig, c, state);
    for (Side side : {Side::Left, Side::Right}) {
      const vehicle::TireContact contact = rig.vehicle().tire(side).contact(state);
      if (!contact.touching || contact.edge) continue;
      ++checked;
      onTop += contact.point[0] > kerbX;
      worst = std::max(worst, std::abs(*render::drawnHeightAt(surface, contact.point[0], contact.point[2]) - contact.point[1]));
    }
  }
  std::cout << "G: " << checked << " contacts checked, " << onTop << " on the kerb's top; worst height error "
            << worst << " m\n";
  EXPECT_GT(checked, 1000);
  EXPECT_GT(onTop, 10);
  EXPECT_LT(worst, 0.01);

  // The snapshot at 3.4 s shows the kerb's top edge as its outline where it is projected: darker than
  // the same picture drawn on level ground.
  const std::string file = (fs::path(run.folder) / "snapshots" / pictures::snapshotFileName({3.4, "side"})).string();
  const render::Image written = render::readPng(file);
  const sim::RecordedConfiguration& c = pictures::nearestConfiguration(run.configurations, 3.4);
  setConfiguration(rig, c, state);
  const render::CameraSpec camera = pictures::snapshotCamera(rig, state, "side");
  render::Renderer renderer(written.width(), written.height());
  const render::SurfaceField level{[](double, double) { return 0.0; }, nullptr};
  const render::Image flat = renderer.render(rig.system(), state, camera, render::RenderStyle{}, &level);
  int points = 0, darker = 0;
  for (double z = 0.6; z <= 1.6; z += 0.1) {  // between the vehicle and the camera
    const auto p = render::projectToPixel(camera, written.width(), written.height(), SimTK::Vec3(kerbX, kerbH, z));
    if (!p || p->x < 0 || p->y < 0 || p->x >= written.width() || p->y >= written.height()) continue;
    ++points;
    darker += written.at(int(p->x), int(p->y)).g + 20 < flat.at(int(p->x), int(p->y)).g;
  }
  std::cout << "G kerb outline: " << darker << " of " << points << " projected points darker\n";
  ASSERT_GE(points, 5);
  EXPECT_GE(darker, points - 1);

  // A snapshot at each event asked for, in the folder, the summary and the report.
  const auto listed = summary["pictures"]["event_snapshots"].get<std::vector<std::string>>();
  std::ifstream html(fs::path(run.folder) / "report.html");
  std::stringstream page;
  page << html.rdbuf();
  int events = 0;
  std::ifstream in(fs::path(run.folder) / "events.csv");
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const std::size_t comma = line.find(',');
    const std::string name = line.substr(comma + 1, line.find(',', comma + 1) - comma - 1);
    if (name != "safety_trigger_platform_force_relative" && name != "pitch_limit_shutdown" && name != "fell") continue;
    ++events;
    pictures::SnapshotRequest r{std::stod(line.substr(0, comma)), "side", name};
    const std::string snapshot = "snapshots/" + pictures::snapshotFileName(r);
    EXPECT_TRUE(fs::exists(fs::path(run.folder) / snapshot)) << snapshot;
    EXPECT_NE(std::find(listed.begin(), listed.end(), snapshot), listed.end()) << snapshot << " not in the summary";
    EXPECT_NE(page.str().find(snapshot), std::string::npos) << snapshot << " not in report.html";
  }
  EXPECT_EQ(events, 3);
  EXPECT_EQ(listed.size(), 3u);
  fs::remove_all(run.folder);
}

TEST(EventSnapshots, FirstSampleAtOrAfterTheEventAndOnePicturePerName) {
  const std::vector<std::pair<double, RunEventKind>> events{
      {1.0, RunEventKind::FootLiftOff}, {1.0, RunEventKind::FootLiftOff}, {2.5, RunEventKind::Fell},
      {3.0, RunEventKind::StepOff}};
  const auto requests =
      pictures::eventSnapshotRequests(events, {RunEventKind::FootLiftOff, RunEventKind::Fell}, {"side", "top"});
  ASSERT_EQ(requests.size(), 4u);  // the two lift-offs (left and right foot) at one time give one picture per view
  EXPECT_EQ(pictures::snapshotFileName(requests[0]), "side-foot_lift_off-t1.00.png");
  EXPECT_EQ(pictures::snapshotFileName(requests[3]), "top-fell-t2.50.png");
  std::vector<sim::RecordedConfiguration> recorded;
  for (double t : {0.0, 1.0, 2.0, 3.0}) recorded.emplace_back(t, SimTK::Vector(1, t));
  EXPECT_EQ(pictures::configurationFor(recorded, requests[3]).first, 3.0);  // 2.5: the sample after, not the nearer 2.0
  EXPECT_EQ(pictures::configurationFor(recorded, requests[0]).first, 1.0);  // on a sample: that one
  EXPECT_EQ(pictures::configurationFor(recorded, {2.4, "side"}).first, 2.0);  // a time: the nearest
  EXPECT_EQ(pictures::configurationFor(recorded, {3.5, "side", "fell"}).first, 3.0);  // after the end: the last
}

TEST(GroundSurfaceCache, BuildsAgainOnlyWhenTheCameraMovesToAnotherSquare) {
  ground::GroundSpec spec;
  ground::HeightFeature kerb;
  kerb.x = 4.0;
  kerb.height = 0.03;  // a step across the whole path
  spec.features.push_back(kerb);
  const ground::GroundProfile profile(spec);
  pictures::GroundSurfaceCache cache(profile);
  const render::RenderStyle style;
  const auto at = [](double x) { return render::cameraForView("side", SimTK::Vec3(x, 0.6, 0), {3.6}); };
  cache.surfaceFor(at(3.80), style);
  const double shadowX = cache.surfaceFor(at(3.95), style).shadowPoint[0];  // same square: kept, its shadow plane moved
  EXPECT_EQ(cache.builds(), 1);
  EXPECT_EQ(shadowX, 3.95);
  EXPECT_GT(cache.surfaceFor(at(4.40), style).edgeCells, 0);  // the next square: built again, the kerb in it
  EXPECT_EQ(cache.builds(), 2);
}

}  // namespace
}  // namespace ridersim

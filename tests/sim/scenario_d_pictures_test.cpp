// Scenario D's snapshots show what the paper's Fig. 20 describes: the driver standing before the panic
// crouch at t = 12 s and crouched after it, read from the pictures' pixels; and the run takes a
// snapshot at each safety event by itself. Run on D's external-set-point version: the pictures are of
// the crouch (motions/panic-crouch.yaml, the same crouch as D's), whatever assigns the set-point, and
// that version's cruise does not depend on how the driver leans.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "core/paths.h"
#include "outputs/single_run.h"
#include "pictures/replay.h"
#include "render/camera.h"
#include "render/png_io.h"
#include "scenario/scenario_loader.h"
#include "sim_test_support.h"

namespace ridersim {
namespace {

namespace fs = std::filesystem;
using test::CsvTable;

constexpr int kWidth = 480, kHeight = 360;  // [px]
constexpr double kStanding = 11.5, kCrouched = 12.6;  // [s], the scenario's snapshot times

/// The driver's segments are skin-coloured (driver/driver_decoration.h): red above green above blue,
/// clearly warm, and lit. Nothing else in the scene is: the sky and ground are grey-blue and grey, the
/// vehicle grey, blue, black and white.
bool isSkin(render::Rgba8 p) { return p.r > 90 && p.r > p.g && p.g > p.b && p.r - p.b > 40; }

/// The topmost row holding at least two skin pixels (the top of the driver's head); -1 if none.
int topmostSkinRow(const render::Image& image) {
  for (int y = 0; y < image.height(); ++y) {
    int count = 0;
    for (int x = 0; x < image.width(); ++x) count += isSkin(image.at(x, y));
    if (count >= 2) return y;
  }
  return -1;
}

/// Picture row [px from the top] of the driver's recorded whole-body COM at time t, seen by the side
/// camera of the snapshot at t (which follows the chassis).
double comRowInSideSnapshot(const pictures::RecordedRun& run, const CsvTable& series, double t) {
  const auto time = series.column("time_s");
  std::size_t k = 0;
  for (std::size_t i = 0; i < time.size(); ++i)
    if (std::abs(time[i] - t) < std::abs(time[k] - t)) k = i;
  const SimTK::Vec3 com(series.column("driver_com_x_m")[k], series.column("driver_com_y_m")[k],
                        series.column("driver_com_z_m")[k]);
  const model::Rig& rig = *run.model.rig;
  SimTK::State state = rig.system().getDefaultState();
  const sim::RecordedConfiguration& c = pictures::nearestConfiguration(run.configurations, t);
  state.setTime(c.first);
  state.updQ() = c.second;
  rig.system().realize(state, SimTK::Stage::Position);
  const auto pixel = render::projectToPixel(pictures::snapshotCamera(rig, state, "side"), kWidth, kHeight, com);
  EXPECT_TRUE(pixel.has_value());
  return pixel ? pixel->y : 0.0;
}

/// Scenario D (external set-point) up to just after the crouch (12.7 s instead of 18 s: the braking is tested elsewhere),
/// with small side-view snapshots. One test, one run (ctest runs each test in its own process).
TEST(ScenarioDPictures, DriverStandsBeforeTheCrouchIsCrouchedAfterAndEachSafetyEventHasASnapshot) {
  const std::vector<scenario::ScenarioOverride> overrides{
      {"duration_s", "12.7"},
      {"outputs.plots", "false"},
      {"outputs.snapshots", "{times_s: [11.5, 12.6], views: [side], width_px: 480, height_px: 360}"}};
  const scenario::Scenario sc = scenario::loadScenario(dataPath("scenarios/D-external-setpoint-panic-crouch.yaml"), overrides).scenario;
  outputs::RunOptions options;
  options.outputFolder = test::freshFolder("scenario_d_pictures");
  const std::string folder = options.outputFolder;
  const outputs::RunResult result = outputs::runScenario(sc, options);
  ASSERT_EQ(result.status, sim::RunStatus::Complete) << result.message;
  ASSERT_TRUE(result.summary["safety"]["triggered"].get<bool>());

  // A snapshot at each safety event (events.csv: time_s,event,value,detail), listed in the summary.
  const auto listed = result.summary["pictures"]["snapshots"].get<std::vector<std::string>>();
  int safetyEvents = 0;
  std::ifstream in(folder + "/events.csv");
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const std::size_t comma = line.find(',');
    const std::string name = line.substr(comma + 1, line.find(',', comma + 1) - comma - 1);
    if (name.rfind("safety_trigger", 0) != 0) continue;
    ++safetyEvents;
    const std::string file = "snapshots/" + pictures::snapshotFileName({std::stod(line.substr(0, comma)), "side"});
    EXPECT_TRUE(fs::exists(fs::path(folder) / file)) << file;
    EXPECT_NE(std::find(listed.begin(), listed.end(), file), listed.end()) << file << " not in the summary";
  }
  EXPECT_GE(safetyEvents, 1);

  // Standing, then crouched: the top of the driver (the head) moves down in the side view.
  const auto picture = [&](double t) {
    return render::readPng((fs::path(folder) / "snapshots" / pictures::snapshotFileName({t, "side"})).string());
  };
  const render::Image standing = picture(kStanding), crouched = picture(kCrouched);
  ASSERT_EQ(standing.width(), kWidth);
  ASSERT_EQ(standing.height(), kHeight);
  const int topStanding = topmostSkinRow(standing), topCrouched = topmostSkinRow(crouched);
  ASSERT_GT(topStanding, 0) << "no driver in the standing picture (or the head is cut off)";
  ASSERT_GT(topCrouched, 0) << "no driver in the crouched picture";
  const double measuredDrop = topCrouched - topStanding;  // [px], image rows grow downward

  // Expected: the recorded whole-body COM drop (about 0.1 m, motions/panic-crouch.yaml) seen through
  // each snapshot's camera, Δc. The head drops with the body above the hips (Winter: 68 % of the mass),
  // which drops more than the COM because the feet stay on the platform and the shanks barely move:
  // about Δc / (0.68 + 0.10 for the thighs' half drop) = 1.3 Δc, and more if the hip flexion tips the
  // trunk forward. So at least Δc (less a pixel of rounding at each end), and less than 1.8 Δc.
  const pictures::RecordedRun run = pictures::loadRecordedRun(folder);
  const CsvTable series(folder + "/timeseries.csv");
  const double expectedDrop =
      comRowInSideSnapshot(run, series, kCrouched) - comRowInSideSnapshot(run, series, kStanding);
  std::cout << "top of the driver " << topStanding << " -> " << topCrouched << " px; COM drop seen by the camera "
            << expectedDrop << " px\n";
  EXPECT_GT(expectedDrop, 5.0) << "the recorded COM should drop by many pixels";
  EXPECT_GE(measuredDrop, expectedDrop - 2);
  EXPECT_LT(measuredDrop, 1.8 * expectedDrop);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace ridersim

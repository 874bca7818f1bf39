// `ridersim render`: pictures of a finished run replayed from its recorded configurations, the same
// bytes as the run's own snapshots, and clear errors (exit status 2) for bad requests.

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/run_cli.h"
#include "core/paths.h"
#include "render/png_io.h"
#include "sim/sim_test_support.h"

namespace ridersim {
namespace {

namespace fs = std::filesystem;
using test::runCli;

using test::readAll;

fs::path testRoot() {
  static const fs::path root = test::scratchPath("render");
  return root;
}

/// Every PNG under `folder`, recursively.
std::vector<std::string> pngsUnder(const fs::path& folder) {
  std::vector<std::string> out;
  if (!fs::exists(folder)) return out;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    if (e.path().extension() == ".png") out.push_back(e.path().string());
  return out;
}

/// One short run of scenario B (segmented driver) made through the CLI with --set overrides, among them
/// a shorter subject: a replay that forgot the overrides would draw a different driver.
class RenderCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(testRoot());
    run_ = (testRoot() / "run").string();
    const test::CliResult r = runCli(
        "run '" + dataPath("scenarios/B-setpoint-moving-driver.yaml") + "' --out '" + run_ +
        "' --set duration_s=0.3 --set outputs.plots=false --set subject.height_m=1.6"
        " --set 'outputs.snapshots={times_s: [0.1, 0.25], views: [side, three-quarter], width_px: 160,"
        " height_px: 120}'");
    ASSERT_EQ(r.status, 0) << r.out;
  }
  static void TearDownTestSuite() { fs::remove_all(testRoot()); }

  static std::string out(const std::string& name) { return (testRoot() / name).string(); }
  static test::CliResult render(const std::string& arguments) { return runCli("render '" + run_ + "' " + arguments); }

  static std::string run_;
};

std::string RenderCommand::run_;

TEST_F(RenderCommand, RunRecordsItsOverridesAndAbsoluteScenarioFile) {
  const nlohmann::json s = nlohmann::json::parse(readAll(run_ + "/summary.json"));
  EXPECT_TRUE(fs::path(s["scenario_file"].get<std::string>()).is_absolute());
  const auto overrides = s["overrides"].get<std::vector<std::string>>();
  ASSERT_EQ(overrides.size(), 4u);
  EXPECT_EQ(overrides[0], "duration_s=0.3");
  EXPECT_EQ(overrides[2], "subject.height_m=1.6");
}

TEST_F(RenderCommand, ReplayIsByteIdenticalToTheRunsOwnSnapshots) {
  const test::CliResult r = render("--time 0.1 --time 0.25 --view side --view three-quarter --out '" +
                                   out("replayed") + "'");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* name : {"side-t0.10.png", "side-t0.25.png", "three-quarter-t0.10.png", "three-quarter-t0.25.png"}) {
    const std::string replayed = out("replayed/") + name, original = run_ + "/snapshots/" + name;
    ASSERT_TRUE(fs::exists(replayed)) << r.out;
    const render::PngInfo info = render::readPngInfo(replayed);
    EXPECT_EQ(info.width, 160);
    EXPECT_EQ(info.height, 120);
    EXPECT_TRUE(readAll(replayed) == readAll(original)) << name << " differs from the run's snapshot";
  }
}

TEST_F(RenderCommand, ReplayWithoutTheRecordedOverridesDrawsAnotherDriver) {
  // The same run with its summary's overrides removed rebuilds the 1.75 m subject of the file: the
  // byte-identity above holds only because the overrides are replayed.
  const std::string copy = out("no-overrides");
  fs::create_directories(copy);
  fs::copy_file(run_ + "/states.csv", copy + "/states.csv");
  nlohmann::json s = nlohmann::json::parse(readAll(run_ + "/summary.json"));
  s["overrides"] = nlohmann::json::array({"duration_s=0.3"});
  std::ofstream(copy + "/summary.json") << s.dump();
  const test::CliResult r = runCli("render '" + copy + "' --time 0.25 --view side --width 160 --height 120 --out '" +
                                   out("other.png") + "'");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_FALSE(readAll(out("other.png")) == readAll(run_ + "/snapshots/side-t0.25.png"));
}

TEST_F(RenderCommand, SinglePictureToAFileOfTheRequestedSize) {
  const test::CliResult r = render("--time 0.2 --view front --width 90 --height 50 --out '" + out("front.png") + "'");
  ASSERT_EQ(r.status, 0) << r.out;
  const render::PngInfo info = render::readPngInfo(out("front.png"));
  EXPECT_EQ(info.width, 90);
  EXPECT_EQ(info.height, 50);
  EXPECT_NE(r.out.find("recorded t = 0.200 s"), std::string::npos) << r.out;
}

TEST_F(RenderCommand, FolderWithoutARunIsExitStatus2) {
  const std::string empty = out("empty");
  fs::create_directories(empty);
  const test::CliResult r = runCli("render '" + empty + "' --time 0.1");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("no finished run"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("summary.json"), std::string::npos) << r.out;
}

TEST_F(RenderCommand, RunWithoutStatesIsExitStatus2) {
  // What an interrupted run leaves: a summary, but states.csv only as a ".part" file.
  const std::string partial = out("partial");
  fs::create_directories(partial);
  fs::copy_file(run_ + "/summary.json", partial + "/summary.json");
  const test::CliResult r = runCli("render '" + partial + "' --time 0.1");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("states.csv"), std::string::npos) << r.out;
  EXPECT_TRUE(pngsUnder(partial).empty());
}

/// A copy of the run whose states.csv is `edit` applied to the recorded lines.
std::string runWithStates(const std::string& run, const std::string& name,
                          const std::function<void(std::vector<std::string>&)>& edit) {
  const std::string copy = (testRoot() / name).string();
  fs::remove_all(copy);
  fs::create_directories(copy);
  fs::copy_file(run + "/summary.json", copy + "/summary.json");
  std::vector<std::string> lines;
  std::istringstream in(readAll(run + "/states.csv"));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  edit(lines);
  std::ofstream out(copy + "/states.csv", std::ios::binary);
  for (const std::string& line : lines) out << line << '\n';
  return copy;
}

/// The value of column `column` (0 = time) of a CSV line replaced by `value`.
std::string withCell(const std::string& line, int column, const std::string& value) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  cells.at(static_cast<std::size_t>(column)) = value;
  std::string out;
  for (const std::string& c : cells) out += (out.empty() ? "" : ",") + c;
  return out;
}

// states.csv is input like any other (lines[i] is line i + 1 of the file): a damaged one is exit status 2 naming the file and the line,
// never a picture of an infinite configuration with exit status 0.
TEST_F(RenderCommand, DamagedStatesAreExitStatus2NamingTheFileAndLine) {
  struct Damage {
    const char* name;
    std::function<void(std::vector<std::string>&)> edit;
    const char* message;
  };
  const std::vector<Damage> damages = {
      {"nan", [](auto& l) { l[5] = withCell(l[5], 3, "nan"); }, "states.csv:6: error: run: column 4: expected a finite number"},
      {"infinity", [](auto& l) { l[5] = withCell(l[5], 2, "inf"); }, "states.csv:6: error: run: column 3: expected a finite number"},
      {"huge", [](auto& l) { l[5] = withCell(l[5], 2, "1e300"); }, "states.csv:6: error: run: column 3: expected a finite number within"},
      {"crlf", [](auto& l) { for (auto& x : l) x += "\r"; }, "states.csv:1: error: run: the line ends in CR LF"},
      {"short-row", [](auto& l) { l[7] = l[7].substr(0, l[7].rfind(',')); }, "states.csv:8: error: run: 47 values for 48 columns"},
      {"trailing-comma", [](auto& l) { l[7] += ","; }, "states.csv:8: error: run: 49 values for 48 columns"},
      {"time-backwards", [](auto& l) { l[9] = withCell(l[9], 0, "0.001"); }, "states.csv:10: error: run: times must increase"},
      {"time-repeated", [](auto& l) { l[9] = withCell(l[9], 0, l[8].substr(0, l[8].find(','))); },
       "states.csv:10: error: run: times must increase"},
      {"spaces", [](auto& l) { l[4] = withCell(l[4], 1, " 0.5"); }, "states.csv:5: error: run: column 2: ' 0.5' is not a number"},
  };
  for (const Damage& d : damages) {
    const std::string copy = runWithStates(run_, std::string("damaged-") + d.name, d.edit);
    const test::CliResult r = runCli("render '" + copy + "' --time 0.1 --view side --out '" + out(std::string("pictures-") + d.name) + "'");
    EXPECT_EQ(r.status, 2) << d.name << "\n" << r.out;
    EXPECT_NE(r.out.find(d.message), std::string::npos) << d.name << "\n" << r.out;
    EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out(std::string("pictures-") + d.name))) << d.name;
  }
}

TEST_F(RenderCommand, StatesThatAreNotAFileAreExitStatus2) {
  const std::string copy = out("states-not-a-file");
  fs::remove_all(copy);
  fs::create_directories(copy);
  fs::copy_file(run_ + "/summary.json", copy + "/summary.json");
  for (const auto& [target, message] : {std::pair<std::string, std::string>{"/dev/zero", "is a device"},
                                        {copy + "/states.csv", "too many levels of symbolic links"}}) {
    fs::remove(copy + "/states.csv");
    fs::create_symlink(target, copy + "/states.csv");
    const test::CliResult r = runCli("render '" + copy + "' --time 0.1 --view side --out '" + out("pictures-special") + "'");
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find("states.csv: error: run: " + message), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
  }
  fs::remove(copy + "/summary.json");
  fs::create_symlink("/dev/zero", copy + "/summary.json");
  const test::CliResult r = runCli("render '" + copy + "' --time 0.1");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("summary.json: error: is a device"), std::string::npos) << r.out;
}

// A states.csv cut inside its last value ("-8.12e-13" cut to "-8.1") still parses as numbers; the
// missing line end is what tells it was cut.
TEST_F(RenderCommand, StatesCutInsideTheirLastLineAreExitStatus2NamingTheLine) {
  const std::string copy = runWithStates(run_, "states-cut", [](auto&) {});
  const std::string states = readAll(copy + "/states.csv");
  const auto lines = std::count(states.begin(), states.end(), '\n');
  const std::string cut = states.substr(0, states.size() - 4);  // the line end and three digits
  std::ofstream(copy + "/states.csv", std::ios::binary | std::ios::trunc) << cut;
  const test::CliResult r = runCli("render '" + copy + "' --time 0.1 --view side --out '" + out("pictures-cut") + "'");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("states.csv:" + std::to_string(lines) + ": error: run: the last line is cut short"),
            std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out("pictures-cut")));
}

// The run folder itself given as a loop of links: exit status 2 naming it, not an internal error.
TEST_F(RenderCommand, ARunFolderThatIsALoopOfLinksIsExitStatus2) {
  const std::string loop = out("loop-a");
  fs::remove(loop);
  fs::remove(out("loop-b"));
  fs::create_symlink(out("loop-b"), loop);
  fs::create_symlink(loop, out("loop-b"));
  const test::CliResult r = runCli("render '" + loop + "' --time 0.1");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("'" + loop + "' cannot be read"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
}

TEST_F(RenderCommand, TimeOutsideTheRunIsExitStatus2NamingTheRange) {
  for (const char* time : {"0.5", "-0.1"}) {
    const test::CliResult r = render(std::string("--time ") + time + " --view side --out '" + out("late") + "'");
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find("--time"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("outside the run, which recorded 0 s to 0.3 s"), std::string::npos) << r.out;
  }
  EXPECT_TRUE(pngsUnder(out("late")).empty());
}

TEST_F(RenderCommand, UnknownViewIsExitStatus2ListingTheKnownViews) {
  const test::CliResult r = render("--time 0.1 --view sidee --out '" + out("view") + "'");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("sidee"), std::string::npos) << r.out;
  for (const char* known : {"side", "front", "three-quarter", "top", "follow"})
    EXPECT_NE(r.out.find(known), std::string::npos) << known << " not listed: " << r.out;
  EXPECT_TRUE(pngsUnder(out("view")).empty());
}

TEST_F(RenderCommand, UnwritableOutputIsExitStatus2AndWritesNothing) {
  // A path below a regular file cannot be created, whoever runs the test (root ignores permissions).
  const std::string blocker = out("blocker");
  std::ofstream(blocker) << "x";
  for (const std::string& target : {blocker + "/pictures", blocker + "/one.png"}) {
    const test::CliResult r = render("--time 0.1 --view side --out '" + target + "'");
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find("--out"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(blocker), std::string::npos) << r.out;
  }
  // One file for two pictures: refused before anything is drawn.
  const test::CliResult two = render("--time 0.1 --time 0.2 --view side --out '" + out("two.png") + "'");
  EXPECT_EQ(two.status, 2) << two.out;
  EXPECT_NE(two.out.find("give a folder"), std::string::npos) << two.out;
  EXPECT_FALSE(fs::exists(out("two.png")));
}

}  // namespace
}  // namespace ridersim

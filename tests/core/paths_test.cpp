// Where a path named in a file is looked for: beside the file first, then, for the shipped data
// folders, in the data folder, so that a shipped scenario copied anywhere keeps working.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/paths.h"
#include "../support/temp_folder.h"

namespace ridersim {
namespace {

namespace fs = std::filesystem;

TEST(Paths, AShippedScenarioCopiedElsewhereFindsItsDataInTheDataFolder) {
  test::TempFolder folder;
  const std::string copy = (folder / "my-subject.yaml");
  EXPECT_EQ(resolveBeside(copy, "../bodies/vehicle.yaml"),
            (fs::path(dataDirectory()) / "bodies/vehicle.yaml").lexically_normal().string());
  EXPECT_EQ(resolveBeside(copy, "../motions/panic-crouch.yaml"),
            (fs::path(dataDirectory()) / "motions/panic-crouch.yaml").lexically_normal().string());
}

TEST(Paths, AShippedStudyCopiedElsewhereFindsItsBaseScenariosInTheDataFolder) {
  test::TempFolder folder;
  const std::string copy = (folder / "my-study.yaml");
  const fs::path scenarios = (fs::path(dataDirectory()) / "scenarios").lexically_normal();
  EXPECT_EQ(resolveBeside(copy, "../D-panic-crouch-safety.yaml"), (scenarios / "D-panic-crouch-safety.yaml").string());
  EXPECT_EQ(resolveBeside(copy, "../homologation/pothole-5cm.yaml"), (scenarios / "homologation/pothole-5cm.yaml").string());
  // Nothing of that name shipped either: named beside the copy, where its error says it is missing.
  EXPECT_EQ(resolveBeside(copy, "../no-such-scenario.yaml"), (folder.path().parent_path() / "no-such-scenario.yaml").string());
}

TEST(Paths, AFileBesideWinsAndAnythingElseStaysBeside) {
  test::TempFolder folder;
  fs::create_directories(folder / "sub");
  fs::create_directories(folder / "bodies");
  std::ofstream(folder / "bodies/vehicle.yaml") << "mine\n";
  const std::string scenario = (folder / "sub/s.yaml");
  // The user's own bodies/vehicle.yaml, beside the scenario's folder, is used, not the shipped one.
  EXPECT_EQ(resolveBeside(scenario, "../bodies/vehicle.yaml"), (folder / "bodies/vehicle.yaml"));
  // Not found anywhere: named beside the file, where its error will say it is missing.
  EXPECT_EQ(resolveBeside(scenario, "../bodies/no-such-file.yaml"), (folder / "bodies/no-such-file.yaml"));
  // Not a shipped folder: never looked for in the data folder, even if a file of that name exists there.
  EXPECT_EQ(resolveBeside(scenario, "../src/core/paths.h"), (folder / "src/core/paths.h"));
  // A dangling link beside is an entry there: its own error names it, not a shipped file.
  fs::create_symlink(folder / "nowhere.yaml", folder / "sub/vehicle-link.yaml");
  EXPECT_EQ(resolveBeside(scenario, "vehicle-link.yaml"), (folder / "sub/vehicle-link.yaml"));
  EXPECT_EQ(resolveBeside(scenario, ""), "");
  EXPECT_EQ(resolveBeside(scenario, "/abs/olute.yaml"), "/abs/olute.yaml");
}

}  // namespace
}  // namespace ridersim

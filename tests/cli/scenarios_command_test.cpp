// A new user's first commands: the version, the list of shipped scenarios, and a shipped scenario
// copied somewhere else, which still finds the shipped bodies/ and motions/ it names.

#include <gtest/gtest.h>

#include <filesystem>

#include "cli/background_cli.h"
#include "cli/run_cli.h"
#include "core/paths.h"
#include "sim/sim_test_support.h"

namespace ridersim {
namespace {

namespace fs = std::filesystem;
using test::runCli;

TEST(FirstCommands, VersionAndHelpAnswerUnderEveryNameANewUserTries) {
  for (const char* word : {"--version", "-V", "version"}) {
    const auto r = runCli(word);
    EXPECT_EQ(r.status, 0) << word << r.out;
    EXPECT_EQ(r.out.rfind("ridersim ", 0), 0u) << word << r.out;
  }
  const auto help = runCli("help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("ridersim run scenarios/D-panic-crouch-safety.yaml"), std::string::npos) << help.out;
}

TEST(FirstCommands, ScenariosListsEveryShippedScenarioWithItsDescriptionAndNoStudy) {
  const auto r = runCli("scenarios");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("scenarios/D-panic-crouch-safety.yaml\n    Driver-assigned set-point; panic crouch"), std::string::npos)
      << r.out;
  for (const auto& e : fs::directory_iterator(dataPath("scenarios")))
    if (e.path().extension() == ".yaml")
      EXPECT_NE(r.out.find("scenarios/" + e.path().filename().string() + "\n"), std::string::npos) << e.path();
  EXPECT_EQ(r.out.find("scenarios/studies/"), std::string::npos) << r.out;
}

// The scenario's paths are relative to it (../bodies/vehicle.yaml, ../motions/...): copied into an
// empty folder it finds them in the data folder, runs, and records where they came from.
TEST(FirstCommands, AShippedScenarioCopiedIntoAnEmptyFolderRuns) {
  const std::string folder = test::freshFolder("copied_scenario");
  fs::create_directories(folder);
  const std::string copy = folder + "/my-subject.yaml";
  fs::copy_file(dataPath("scenarios/D-panic-crouch-safety.yaml"), copy);
  const auto r = runCli("run " + copy + " --out " + folder + "/out --set duration_s=0.5 --set outputs.plots=false" +
                        " --set 'outputs.snapshots={times_s: [], every_s: 0}' --set subject.mass_kg=82");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::exists(folder + "/out/summary.json"));
}

}  // namespace
}  // namespace ridersim

// `ridersim design`: text and JSON output, and exit status 2 with a clear message on bad input.

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/run_cli.h"
#include "core/paths.h"

namespace ridersim {
namespace {

using test::runCli;

std::string writeVehicleVariant(const std::string& name, const std::string& pattern,
                                const std::string& replacement) {
  std::ifstream in(dataPath("bodies/vehicle.yaml"));
  std::stringstream s;
  s << in.rdbuf();
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << std::regex_replace(s.str(), std::regex(pattern), replacement,
                                            std::regex_constants::format_first_only);
  return path;
}

TEST(DesignCommand, JsonHasTheDocumentedKeysAndThePapersGains) {
  const auto r = runCli("design --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("gains").size(), 4u);
  EXPECT_NEAR(j["gains"][0].get<double>(), -6423, 0.005 * 6423);
  EXPECT_NEAR(j["gains"][3].get<double>(), -409, 0.005 * 409);
  EXPECT_EQ(j.at("open_loop_eigenvalues").size(), 4u);
  EXPECT_EQ(j.at("closed_loop_eigenvalues").size(), 4u);
  EXPECT_EQ(j.at("closed_loop_eigenvalues")[0].size(), 2u);
  ASSERT_EQ(j.at("natural_frequencies_rad_s").size(), 2u);
  ASSERT_EQ(j.at("mode_shapes").size(), 2u);
  EXPECT_DOUBLE_EQ(j["mode_shapes"][0][1].get<double>(), 1.0);
}

TEST(DesignCommand, TextReportListsEveryFigure) {
  const auto r = runCli("design --poles '-2,-3,-4±1i'");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* part : {"Open-loop eigenvalues", "Controllable: yes", "Gains G",
                           "Closed-loop eigenvalues", "omega1", "mode shapes"})
    EXPECT_NE(r.out.find(part), std::string::npos) << part;
}

TEST(DesignCommand, BadPolesExitWithStatus2) {
  for (const char* poles : {"'-5+1i,-5-2i,-1,-2'", "'1,-2,-3,-4'", "'-1,-2,-3'", "'x'"}) {
    const auto r = runCli(std::string("design --poles ") + poles);
    EXPECT_EQ(r.status, 2) << poles << ": " << r.out;
    EXPECT_NE(r.out.find("--poles"), std::string::npos) << r.out;
  }
}

TEST(DesignCommand, MissingVehicleFileExitsWithStatus2NamingIt) {
  const auto r = runCli("design --vehicle /nonexistent/v.yaml");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("/nonexistent/v.yaml"), std::string::npos);
}

TEST(DesignCommand, BadVehicleValuesExitWithStatus2NamingFileKeyAndLine) {
  const std::string path = writeVehicleVariant("negative_mass.yaml", "  mass_kg: 89", "  mass_kg: -89");
  const auto r = runCli("design --vehicle " + path);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(std::regex_search(r.out, std::regex("negative_mass\\.yaml:[0-9]+:[0-9]+: error: "
                                                  "lumped\\.mass_kg: expected a number in \\[1, 2000\\]")))
      << r.out;
}

TEST(DesignCommand, NonNumericValueExitsWithStatus2) {
  const std::string path = writeVehicleVariant("text_value.yaml", "radius_m: 0.22", "radius_m: big");
  const auto r = runCli("design --vehicle " + path);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("wheel.radius_m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'big'"), std::string::npos) << r.out;
}

TEST(DesignCommand, UnknownOptionExitsWithStatus2) {
  EXPECT_EQ(runCli("design --polez 1").status, 2);
  EXPECT_EQ(runCli("fly").status, 2);
}

}  // namespace
}  // namespace ridersim

// `ridersim scale`: table, CSV and YAML output in SI and paper units, and exit status 2 on bad input.

#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "cli/run_cli.h"

namespace ridersim {
namespace {

using test::runCli;

std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    std::string cell;
    while (std::getline(l, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST(ScaleCommand, CsvHasTheDocumentedColumnsAndSixteenSegments) {
  const auto r = runCli("scale --height 1.75 --mass 70 --format csv");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto rows = csvRows(r.out);
  ASSERT_EQ(rows.size(), 17u) << r.out;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')),
            "segment,mass_kg,com_x_m,com_y_m,com_z_m,Jx_kgm2,Jy_kgm2,Jz_kgm2,length_m");
  double mass = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 9u);
    mass += std::stod(rows[i][1]);
    if (rows[i][0] == "L_Calf") {
      EXPECT_DOUBLE_EQ(std::stod(rows[i][1]), 3.255);
    }
    if (rows[i][0] == "L_Thigh") {
      EXPECT_NEAR(std::stod(rows[i][8]), 0.245 * 1.75, 1e-5);
    }
  }
  EXPECT_NEAR(mass, 70, 1e-4);
}

TEST(ScaleCommand, PaperTableInPaperUnitsIsTableIII) {
  const auto r = runCli("scale --table paper --units paper --format csv");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')),
            "segment,mass_kg,com_x_mm,com_y_mm,com_z_mm,Jx_kgmm2,Jy_kgmm2,Jz_kgmm2,length_mm");
  bool thigh = false, hand = false;
  for (const auto& row : csvRows(r.out)) {
    if (row[0] == "L_Thigh") {
      thigh = true;
      EXPECT_EQ(row[1], "7");
      EXPECT_EQ(row[2], "-108");
      EXPECT_EQ(row[3], "752");
      EXPECT_EQ(row[4], "-86");
      EXPECT_EQ(row[5], "137600");
      EXPECT_EQ(row[6], "35000");
      EXPECT_EQ(row[7], "144400");
    }
    if (row[0] == "L_Hand") {
      hand = true;
      EXPECT_EQ(row[6], "370.84");
      EXPECT_EQ(row[7], "968.9");
    }
  }
  EXPECT_TRUE(thigh && hand) << r.out;
}

TEST(ScaleCommand, TableFormatPrintsSourceCorrectionAndWholeBody) {
  const auto r = runCli("scale --height 1.80 --mass 85 --table zatsiorsky");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* part : {"table 'zatsiorsky'", "Raw segment mass sum", "correction factor",
                           "R_Foot", "whole body", "[kg·m²]"})
    EXPECT_NE(r.out.find(part), std::string::npos) << part << "\n" << r.out;
}

TEST(ScaleCommand, YamlParsesAndHoldsEverySegmentWithItsLandmarks) {
  const auto r = runCli("scale --height 1.62 --mass 55 --sex female --table deleva --format yaml");
  ASSERT_EQ(r.status, 0) << r.out;
  const YAML::Node doc = YAML::Load(r.out);
  EXPECT_EQ(doc["table"].as<std::string>(), "deleva");
  EXPECT_EQ(doc["subject"]["sex"].as<std::string>(), "female");
  ASSERT_EQ(doc["segments"].size(), 16u);
  EXPECT_NEAR(doc["segments"]["L_Thigh"]["length_m"].as<double>(), 0.3685 * 1.62 / 1.735, 1e-5);
  EXPECT_EQ(doc["segments"]["L_Thigh"]["parent"].as<std::string>(), "Pelvis");
  EXPECT_TRUE(doc["segments"]["Torso"]["landmarks_m"]["R_shoulder"].IsSequence());
  EXPECT_EQ(doc["segments"]["R_Foot"]["inertia_kgm2"].size(), 3u);
}

TEST(ScaleCommand, ComparePaperPrintsModelAndTableIIIHeightsSideBySide) {
  const auto r = runCli("scale --height 1.75 --mass 70 --compare-paper --units paper");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("beside Table III"), std::string::npos) << r.out;
  // "L_Thigh   <model>   752   <diff>%": every segment row carries Table III's height.
  EXPECT_TRUE(std::regex_search(r.out, std::regex("\\nL_Thigh +[0-9.]+ +752 +-?[0-9.]+%")))
      << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("\\nwhole body +9[5-9][0-9](\\.[0-9]+)? +970\\.8")))
      << r.out;
}

TEST(ScaleCommand, WarningsGoToStderrAndDoNotFail) {
  const std::string args = "scale --height 1.95 --mass 110 --table zatsiorsky --format csv";
  const auto all = runCli(args);
  EXPECT_EQ(all.status, 0);
  EXPECT_NE(all.out.find("warning: height: height 1.95 m is outside"), std::string::npos) << all.out;
  const auto stdoutOnly = runCli(args + " 2>/dev/null | cat");
  EXPECT_EQ(stdoutOnly.out.find("warning"), std::string::npos) << stdoutOnly.out;
  EXPECT_EQ(stdoutOnly.out.rfind("segment,mass_kg,", 0), 0u) << stdoutOnly.out;
}

TEST(ScaleCommand, BadInputExitsWithStatus2AndSaysWhy) {
  const struct { const char* args; const char* says; } cases[] = {
      {"scale --mass 70", "--height: height must be a number > 0"},
      {"scale --height 1.75 --mass 3", "--mass: mass 3 kg is outside"},
      {"scale --height 175 --mass 70", "is it in metres?"},
      {"scale --height 1.75 --mass 70 --table wintr", "did you mean 'winter'"},
      {"scale --height 1.75 --mass 70 --sex other", "'other' is not a sex"},
      {"scale --height 1.65 --mass 60 --sex female --table zatsiorsky", "no data for female"},
      {"scale --height 0.6 --mass 12 --table zatsiorsky", "a mass of -0.0"},
      {"scale --height 1.75 --mass 70 --format xml", "--format"},
      {"scale --height 1.75 --mass 70 --units imperial", "--units"}};
  for (const auto& c : cases) {
    const auto r = runCli(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.says), std::string::npos) << c.args << "\n" << r.out;
  }
}

}  // namespace
}  // namespace ridersim

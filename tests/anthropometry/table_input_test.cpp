// Bad input to the anthropometry: unknown table or sex, broken table files, regressions that give
// negative masses, impossible subjects (errors) and subjects outside a table's population (warnings).

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "anthropometry/scaling.h"
#include "core/paths.h"
#include "make_subject.h"

namespace ridersim::anthropometry {
namespace {


/// All messages of the InputError `f` throws ("" if it throws none).
template <class F>
std::string inputErrorText(F f) {
  try {
    f();
  } catch (const InputError& e) {
    std::string text;
    for (const Diagnostic& d : e.diagnostics()) text += d.format() + "\n";
    return text;
  }
  return "";
}

std::string shipped(const std::string& relative) {
  std::ifstream in(dataPath(relative));
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `text` with the first match of `pattern` replaced, written to a temporary file.
std::string variantFile(const std::string& text, const std::string& pattern, const std::string& with,
                        const std::string& name) {
  const std::string edited =
      std::regex_replace(text, std::regex(pattern), with, std::regex_constants::format_first_only);
  EXPECT_NE(edited, text) << "pattern not found: " << pattern;
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << edited;
  return path;
}

TEST(TableInput, UnknownTableIsAnErrorWithASuggestion) {
  const std::string text = inputErrorText([] { scale(test::makeSubject(1.75, 70, "wintr")); });
  EXPECT_NE(text.find("unknown segment table 'wintr'"), std::string::npos) << text;
  EXPECT_NE(text.find("did you mean 'winter'"), std::string::npos) << text;
  EXPECT_NE(inputErrorText([] { scale(test::makeSubject(1.75, 70, "/no/such/table.yaml")); }).find("cannot open"),
            std::string::npos);
}

TEST(TableInput, UnknownSexIsAnError) {
  EXPECT_THROW(parseSex("other", "--sex"), InputError);
  EXPECT_EQ(parseSex("female", "--sex"), Sex::Female);
  // A table measured on one sex only refuses the other.
  const std::string text = inputErrorText([] { scale(test::makeSubject(1.65, 60, "zatsiorsky", Sex::Female)); });
  EXPECT_NE(text.find("no data for female"), std::string::npos) << text;
}

TEST(TableInput, MissingFieldInATableFileIsAnErrorNamingFileLineAndKey) {
  const std::string path = variantFile(shipped("bodies/anthropometry/winter.yaml"),
                                       "        com_fraction: 0.433\n", "", "no_com.yaml");
  const std::string text = inputErrorText([&] { scale(test::makeSubject(1.75, 70, path)); });
  EXPECT_TRUE(std::regex_search(text, std::regex("no_com\\.yaml:[0-9]+:[0-9]+: error: "
                                                 "variants\\.any\\.rows\\.calf\\.com_fraction: "
                                                 "missing required key")))
      << text;
}

TEST(TableInput, TableFileErrorsAreAllReportedTogether) {
  std::string text = shipped("bodies/anthropometry/deleva.yaml");
  text = std::regex_replace(text, std::regex("mass_fraction: 0.1416"), "mass_fraction: -0.1416");
  text = std::regex_replace(text, std::regex("torso: \\[middle_trunk, upper_trunk\\]"),
                            "torso: [midle_trunk, upper_trunk]");
  const std::string msg = inputErrorText([&] { parseSegmentTable(text, "broken.yaml"); });
  EXPECT_NE(msg.find("rows.thigh.mass_fraction: expected a number in [0, 1]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'middle_trunk'"), std::string::npos) << msg;
}

TEST(TableInput, MissingSegmentInThePaperTableIsAnError) {
  const std::string path = variantFile(shipped("bodies/driver-paper.yaml"), "  R_Hand: .*\n", "",
                                       "no_hand.yaml");
  const std::string text = inputErrorText([&] { scale(test::makeSubject(0, 0, path)); });
  EXPECT_NE(text.find("segments.R_Hand: missing required key"), std::string::npos) << text;
}

TEST(TableInput, RegressionGivingANegativeMassIsAnErrorNamingTheRow) {
  // A 12 kg, 0.60 m child is a possible human, but Zatsiorsky's thigh equation gives
  // -2.649 + 0.1463 x 12 + 0.0137 x 60 = -0.07 kg.
  const std::string text = inputErrorText([] { scale(test::makeSubject(0.60, 12, "zatsiorsky")); });
  EXPECT_NE(text.find("rows.thigh"), std::string::npos) << text;
  EXPECT_NE(text.find("a mass of -0.0"), std::string::npos) << text;
  EXPECT_NE(text.find("zatsiorsky.yaml"), std::string::npos) << text;
}

TEST(TableInput, ImpossibleSubjectsAreErrors) {
  const struct { double h, m; const char* what; } cases[] = {
      {0, 70, "height must be a number > 0"}, {-1.7, 70, "height must be a number > 0"},
      {0.3, 20, "outside 0.5-2.5 m"},         {175, 70, "is it in metres?"},
      {1.75, 0, "mass must be a number > 0"},  {1.75, 5, "outside 10-300 kg"},
      {1.75, 400, "outside 10-300 kg"},        {1.0, 90, "BMI of 90.0"},
      {2.4, 50, "BMI of 8.7"}};
  for (const auto& c : cases) {
    const std::string text = inputErrorText([&] { scale(test::makeSubject(c.h, c.m, "winter")); });
    EXPECT_NE(text.find(c.what), std::string::npos) << c.h << " m, " << c.m << " kg: " << text;
  }
}

TEST(TableInput, SubjectsOutsideATablesPopulationGetAWarningNamingTheTable) {
  const SegmentSet big = scale(test::makeSubject(1.95, 110, "zatsiorsky"));
  ASSERT_GE(big.warnings.size(), 2u);
  bool height = false, mass = false;
  for (const Diagnostic& d : big.warnings) {
    EXPECT_EQ(d.severity, Diagnostic::Severity::Warning);
    EXPECT_NE(d.message.find("table 'zatsiorsky'"), std::string::npos) << d.message;
    height |= d.key == "height" && d.message.find("1.95 m is outside 1.65-1.85 m") != std::string::npos;
    mass |= d.key == "mass" && d.message.find("110 kg is outside 60-90 kg") != std::string::npos;
  }
  EXPECT_TRUE(height);
  EXPECT_TRUE(mass);
  EXPECT_TRUE(scale(test::makeSubject(1.75, 70, "zatsiorsky")).warnings.empty());
  const SegmentSet woman = scale(test::makeSubject(1.62, 55, "deleva", Sex::Female));
  EXPECT_TRUE(woman.warnings.empty());
}

}  // namespace
}  // namespace ridersim::anthropometry

// bodies/population/*.yaml -> Population: the shipped files load, their models reproduce the survey
// figures they carry, and broken files are rejected naming the file, the line and the key.

#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "core/paths.h"
#include "study/population.h"

namespace ridersim::study {
namespace {

const std::vector<std::string> kShipped = {"us-adults-nhanes", "ansur-ii"};

std::string shippedFile(const std::string& name) { return dataPath("bodies/population/" + name + ".yaml"); }

// ------------------------------------------------------------------------------ shipped files

TEST(PopulationLoader, ShippedFilesLoadWithBothSexesAndTheVehiclesStatureRange) {
  for (const std::string& name : kShipped) {
    SCOPED_TRACE(name);
    const Population p = loadPopulation(shippedFile(name));
    EXPECT_EQ(p.name, name);
    EXPECT_EQ(p.file, shippedFile(name));
    EXPECT_FALSE(p.source.empty());
    ASSERT_EQ(p.sexes.size(), 2u);
    ASSERT_TRUE(p.truncation.has_value());
    EXPECT_DOUBLE_EQ(p.truncation->height.min.value(), 1.45);
    EXPECT_DOUBLE_EQ(p.truncation->height.max.value(), 2.05);
    EXPECT_FALSE(p.truncation->mass.min || p.truncation->mass.max);
  }
}

TEST(PopulationLoader, ShippedNhanesFileHoldsFryarEtAlInSI) {
  const Population p = loadPopulation(shippedFile("us-adults-nhanes"));
  const SexModel& men = p.of(Sex::Male);
  EXPECT_DOUBLE_EQ(men.heightMean, 1.753);
  EXPECT_DOUBLE_EQ(men.heightSd, 0.0748);
  EXPECT_DOUBLE_EQ(men.massMedian, 88.6);
  EXPECT_DOUBLE_EQ(men.logMassSd, 0.232);
  EXPECT_DOUBLE_EQ(men.correlation, 0.47);
  // Table 11 in cm, read into m.
  EXPECT_NEAR(men.publishedHeight.percentiles.at(5), 1.628, 1e-12);
  EXPECT_NEAR(men.publishedHeight.mean.value(), 1.753, 1e-12);
  EXPECT_DOUBLE_EQ(men.publishedMass.percentiles.at(95), 130.3);
  EXPECT_DOUBLE_EQ(p.of(Sex::Female).publishedMass.mean.value(), 77.5);
}

/// Tolerances of the model against the survey: 1.5 cm and 3 kg. NHANES mass is not log-normal (its
/// upper half is wider than its lower half), and a two-parameter fit leaves errors of about 2 kg at
/// women's 5th and 50th percentiles; everything else is within 1.2 kg and 0.5 cm.
constexpr double kHeightTolerance = 0.015;  // [m]
constexpr double kMassTolerance = 3.0;      // [kg]

TEST(PopulationLoader, ShippedModelsReproduceEveryPublishedPercentileAndMean) {
  for (const std::string& name : kShipped) {
    const Population p = loadPopulation(shippedFile(name));
    for (const auto& [sex, m] : p.sexes) {
      SCOPED_TRACE(name + " " + anthropometry::sexName(sex));
      for (const auto& [rank, value] : m.publishedHeight.percentiles)
        EXPECT_NEAR(percentileSubject(p, sex, rank).height, value, kHeightTolerance) << "p" << rank;
      for (const auto& [rank, value] : m.publishedMass.percentiles)
        EXPECT_NEAR(percentileSubject(p, sex, rank).mass, value, kMassTolerance) << "p" << rank;
      ASSERT_TRUE(m.publishedHeight.mean && m.publishedMass.mean);
      EXPECT_NEAR(m.heightMean, *m.publishedHeight.mean, kHeightTolerance);
      EXPECT_NEAR(m.massMean(), *m.publishedMass.mean, kMassTolerance);
    }
  }
}

TEST(PopulationLoader, NhanesCarriesTheThreeDesignPercentilesOfBothQuantities) {
  const Population p = loadPopulation(shippedFile("us-adults-nhanes"));
  for (const auto& [sex, m] : p.sexes)
    for (double rank : {5.0, 50.0, 95.0}) {
      EXPECT_EQ(m.publishedHeight.percentiles.count(rank), 1u);
      EXPECT_EQ(m.publishedMass.percentiles.count(rank), 1u);
    }
}

// ------------------------------------------------------------------------------- broken files

const char* kValid = R"(name: test
format: population
title: a test population
source: nobody (2026)
sexes:
  male:
    height: {mean_m: 1.75, sd_m: 0.07}
    mass: {median_kg: 85, log_sd: 0.2}
    height_log_mass_correlation: 0.5
    published:
      tables: sim::Table 1
      height: {mean_cm: 175, p5_cm: 163.5, p95_cm: 186.5}
      mass: {mean_kg: 86.7}
  female:
    height: {mean_m: 1.62, sd_m: 0.065}
    mass: {median_kg: 70, log_sd: 0.25}
    height_log_mass_correlation: 0.4
    published:
      tables: sim::Table 2
      height: {}
      mass: {}
truncation:
  height_m: [1.45, 2.05]
)";

/// The valid text with the first match of `pattern` replaced.
std::string edited(const std::string& pattern, const std::string& replacement) {
  const std::string out = std::regex_replace(std::string(kValid), std::regex(pattern), replacement,
                                             std::regex_constants::format_first_only);
  EXPECT_NE(out, kValid) << "pattern not found: " << pattern;
  return out;
}

/// The errors of parsing `text` as "broken.yaml" (none if it parses).
std::vector<Diagnostic> errorsOf(const std::string& text) {
  try {
    parsePopulation(text, "broken.yaml");
  } catch (const InputError& e) {
    std::vector<Diagnostic> errors;
    for (const Diagnostic& d : e.diagnostics())
      if (d.severity == Diagnostic::Severity::Error) errors.push_back(d);
    return errors;
  }
  return {};
}

/// Exactly one error, in broken.yaml at a line, at `key`, with `message` in its text.
void expectOneError(const std::string& text, const std::string& key, const std::string& message) {
  const std::vector<Diagnostic> errors = errorsOf(text);
  ASSERT_EQ(errors.size(), 1u) << (errors.empty() ? "no error" : errors[1].format());
  const Diagnostic& d = errors[0];
  EXPECT_EQ(d.file, "broken.yaml");
  EXPECT_GT(d.line, 0);
  EXPECT_EQ(d.key, key);
  EXPECT_NE(d.message.find(message), std::string::npos) << d.format();
}

TEST(PopulationLoader, TheTestFileIsValid) {
  EXPECT_TRUE(errorsOf(kValid).empty());
  const Population p = parsePopulation(kValid, "valid.yaml");
  EXPECT_EQ(p.file, "valid.yaml");
  EXPECT_DOUBLE_EQ(p.of(Sex::Male).publishedHeight.percentiles.at(95), 1.865);
}

TEST(PopulationLoader, MissingKeyIsNamed) {
  expectOneError(edited(R"(mass: \{median_kg: 85, log_sd: 0.2\})", "mass: {median_kg: 85}"),
                 "sexes.male.mass.log_sd", "missing required key");
}

TEST(PopulationLoader, NegativeOrZeroSdIsRejected) {
  expectOneError(edited("sd_m: 0.07", "sd_m: -0.07"), "sexes.male.height.sd_m", "a number in");
  expectOneError(edited("log_sd: 0.25", "log_sd: 0"), "sexes.female.mass.log_sd", "a number in");
}

TEST(PopulationLoader, CorrelationMustLieStrictlyBetweenMinusOneAndOne) {
  for (const char* bad : {"1", "-1", "1.2", "-3"})
    expectOneError(edited("height_log_mass_correlation: 0.5", std::string("height_log_mass_correlation: ") + bad),
                   "sexes.male.height_log_mass_correlation", "strictly between -1 and 1");
  EXPECT_TRUE(errorsOf(edited("height_log_mass_correlation: 0.5", "height_log_mass_correlation: -0.99")).empty());
}

TEST(PopulationLoader, UnknownSexIsRejectedWithASuggestion) {
  expectOneError(edited("  female:", "  femal:"), "sexes.femal", "did you mean 'female'?");
  expectOneError(edited("  female:", "  other:"), "sexes.other", "unknown key");
}

TEST(PopulationLoader, UnknownKeyAndWrongFormatAreRejected) {
  expectOneError(edited("    height_log_mass_correlation: 0.4",
                        "    height_log_mass_correlation: 0.4\n    height_log_mass_corelation: 0.4"),
                 "sexes.female.height_log_mass_corelation", "did you mean 'height_log_mass_correlation'?");
  expectOneError(edited("format: population", "format: segment-table"), "format", "population");
  expectOneError(edited("p95_cm: 186.5", "p97_cm: 186.5"), "sexes.male.published.height.p97_cm",
                 "unknown key");
}

TEST(PopulationLoader, PercentilesMustIncreaseAndTruncationMustBeARange) {
  expectOneError(edited("p95_cm: 186.5", "p95_cm: 160"), "sexes.male.published.height.p95_cm",
                 "must exceed");
  expectOneError(edited(R"(\[1.45, 2.05\])", "[2.05, 1.45]"), "truncation.height_m", "must be below");
  expectOneError(edited(R"(\[1.45, 2.05\])", "[1.45]"), "truncation.height_m", "expected [min, max]");
}

TEST(PopulationLoader, AllProblemsOfAFileAreReportedTogether) {
  std::string text = edited("sd_m: 0.07", "sd_m: -1");
  text = std::regex_replace(text, std::regex("height_log_mass_correlation: 0.4"),
                            "height_log_mass_correlation: 2");
  EXPECT_EQ(errorsOf(text).size(), 2u);
}

TEST(PopulationLoader, MissingFileNamesTheFile) {
  try {
    loadPopulation("no-such-population.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].file, "no-such-population.yaml");
    EXPECT_NE(e.diagnostics()[0].message.find("cannot open"), std::string::npos);
  }
}

TEST(PopulationLoader, AskingForAnAbsentSexNamesThePopulationAndTheSex) {
  const Population p = parsePopulation(edited(R"(  female:(.|\n)*truncation:)", "truncation:"), "men.yaml");
  ASSERT_EQ(p.sexes.size(), 1u);
  try {
    p.of(Sex::Female);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics()[0].key, "sex");
    EXPECT_NE(e.diagnostics()[0].message.find("men.yaml"), std::string::npos);
    EXPECT_NE(e.diagnostics()[0].message.find("female"), std::string::npos);
  }
}

}  // namespace
}  // namespace ridersim::study

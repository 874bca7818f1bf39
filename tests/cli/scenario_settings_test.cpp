// The scenario written back (summary.json's scenario_settings, core/field_json.h over Scenario::fields):
// every setting in its file key and unit, including one given by --set, and loadable again.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/field_json.h"
#include "core/paths.h"
#include "core/units.h"
#include "scenario/scenario_loader.h"

namespace ridersim {
namespace {

const std::string kScenarioD = "scenarios/D-panic-crouch-safety.yaml";

TEST(ScenarioSettings, ASettingGivenBySetIsWrittenInItsFileUnit) {
  const scenario::Scenario sc = scenario::loadScenario(dataPath(kScenarioD), {{"safety.tilt_back.max_tilt_deg", "6"},
                                                          {"safety.force_rise_threshold_N", "200"}})
                          .scenario;
  EXPECT_NEAR(sc.safety.tiltBack.maxTilt, 6 * units::kDegree, 1e-15);
  const nlohmann::json j = fields::toJson(sc);
  EXPECT_NEAR(j.at("safety").at("tilt_back").at("max_tilt_deg").get<double>(), 6, 1e-12);  // degrees, not radians
  EXPECT_DOUBLE_EQ(j.at("safety").at("force_rise_threshold_N").get<double>(), 200);
  EXPECT_NEAR(j.at("safety").at("pitch_limit_deg").get<double>(), 15, 1e-12);  // the default, written too
  EXPECT_EQ(j.at("subject").at("sex"), "male");
  EXPECT_EQ(j.at("safety").at("detectors"), nlohmann::json({"absolute"}));
  EXPECT_TRUE(j.at("safety").at("fault").is_null());  // none given
}

TEST(ScenarioSettings, AWrittenSectionLoadsBackAsTheSameSettings) {
  const scenario::Scenario first = scenario::loadScenario(dataPath(kScenarioD), {{"safety.tilt_back.rate_deg_per_s", "7"},
                                                             {"safety.rider_detection.absent_time_s", "0.4"}})
                             .scenario;
  const nlohmann::json j = fields::toJson(first);
  const scenario::Scenario again = scenario::loadScenario(dataPath(kScenarioD), {{"safety.tilt_back", j.at("safety").at("tilt_back").dump()},
                                                             {"safety.rider_detection",
                                                              j.at("safety").at("rider_detection").dump()}})
                             .scenario;
  EXPECT_NEAR(again.safety.tiltBack.rate, first.safety.tiltBack.rate, 1e-15);
  EXPECT_NEAR(again.safety.tiltBack.gain, first.safety.tiltBack.gain, 1e-15);
  EXPECT_DOUBLE_EQ(again.safety.riderDetection.absentTime, 0.4);
}

}  // namespace
}  // namespace ridersim

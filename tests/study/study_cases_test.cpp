// A study of several base scenarios (`cases:`, a track's elements) and its pass/fail table: each case
// crossed with the grid, its own file and overrides per run, and the verdicts spread over the rider's
// mass (study/pass_fail_table.h).

#include <gtest/gtest.h>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "core/paths.h"
#include "study/pass_fail_table.h"
#include "study/run_inputs_check.h"
#include "study/study_loader.h"
#include "study/study_plan.h"

namespace ridersim::study {
namespace {

std::string scenarioFile(const std::string& name) { return dataPath("scenarios/" + name + ".yaml"); }

StudyPlan twoCases() {
  return planStudy(parseStudy(fmt::format("name: t\nset: {{duration_s: 0.5}}\ncases:\n"
                                          "  - {{name: A, scenario: {}}}\n"
                                          "  - {{name: A slow, scenario: {}, set: {{setpoint.initial_speed_m_per_s: 0.5}}}}\n"
                                          "  - {{name: G, scenario: {}}}\n"
                                          "grid:\n  keys:\n    subject.mass_kg: [70, 100]\n",
                                          scenarioFile("A-setpoint-still-driver"), scenarioFile("A-setpoint-still-driver"),
                                          scenarioFile("G-kerb-3cm")),
                              "cases.yaml"));
}

TEST(StudyCases, EachCaseIsCrossedWithTheGridOnItsOwnScenarioAndOverrides) {
  const StudyPlan plan = twoCases();
  ASSERT_EQ(plan.runs.size(), 6u);
  EXPECT_EQ(plan.variedColumns, (std::vector<std::string>{"case", "subject.mass_kg"}));
  EXPECT_EQ(plan.runs[0].scenarioFile, scenarioFile("A-setpoint-still-driver"));
  EXPECT_EQ(plan.runs[5].scenarioFile, scenarioFile("G-kerb-3cm"));
  EXPECT_EQ(plan.runs[3].varied[0].value, "A slow");
  EXPECT_EQ(plan.runs[3].varied[1].value, "100");
  ASSERT_EQ(plan.runs[3].overrides.size(), 3u);  // the study's, the case's, the grid's
  EXPECT_EQ(plan.runs[3].overrides[1].key, "setpoint.initial_speed_m_per_s");
  // The same overrides on another file are another computation.
  StudyPlan checked = plan;
  EXPECT_NO_THROW(checkRunInputs(checked));
  EXPECT_NE(checked.runs[0].fingerprint, checked.runs[4].fingerprint);
}

TEST(StudyCases, ACaseNeedsANameOfItsOwnAndAScenario) {
  auto error = [](const std::string& body) {
    try {
      parseStudy("name: t\n" + body, "cases.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string a = scenarioFile("A-setpoint-still-driver");
  EXPECT_NE(error(fmt::format("cases:\n  - {{name: x, scenario: {}}}\n  - {{name: x, scenario: {}}}\n", a, a))
                .find("'x' is taken"), std::string::npos);
  EXPECT_NE(error("cases:\n  - {name: x}\n").find("expected the case's scenario file"), std::string::npos);
  EXPECT_NE(error("cases: []\n").find("expected a non-empty list"), std::string::npos);
}

RunRecord verdict(int index, bool passed, std::vector<std::string> failures) {
  RunRecord r;
  r.index = index;
  r.summary = {{"homologation", {{"passed", passed}, {"failures", failures}}}};
  return r;
}

TEST(StudyCases, ThePassFailTableHasACaseARowAndAMassAColumn) {
  const StudyPlan plan = twoCases();
  std::vector<RunRecord> records;
  for (int i = 0; i < 6; ++i) records.push_back(verdict(i, i % 2 == 0, i % 2 ? std::vector<std::string>{"fell", "slip"} : std::vector<std::string>{}));
  records[5] = RunRecord{};
  records[5].index = 5;
  records[5].status = sim::RunStatus::Diverged;
  const std::optional<report::ReportTable> t = passFailTable(plan, records);
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->header, (std::vector<std::string>{"case", "subject.mass_kg = 70", "subject.mass_kg = 100"}));
  ASSERT_EQ(t->rows.size(), 3u);
  EXPECT_EQ(t->rows[1], (std::vector<std::string>{"A slow", "pass", "fell, slip"}));
  EXPECT_EQ(t->rows[2], (std::vector<std::string>{"G", "pass", "diverged"}));  // no verdict: the status
  // A platform-force detector's braking is said beside the verdict; the pitch detector's is not.
  records[0].summary["safety"] = {{"trigger_event", "safety_trigger_platform_force"}, {"braking_start_time_s", 3.7}};
  records[1].summary["safety"] = {{"trigger_event", "safety_trigger_platform_force_relative"},
                                  {"braking_start_time_s", 3.7}};
  records[2].summary["safety"] = {{"trigger_event", "safety_trigger_pitch"}, {"braking_start_time_s", 3.7}};
  records[4].summary["safety"] = {{"trigger_event", "safety_trigger_platform_force"}};  // tripped, not braked
  const std::optional<report::ReportTable> noted = passFailTable(plan, records);
  ASSERT_TRUE(noted.has_value());
  EXPECT_EQ(noted->rows[0][1], "pass; the crouch detector braked");
  EXPECT_EQ(noted->rows[0][2], "fell, slip; the crouch detector braked");
  EXPECT_EQ(noted->rows[1][1], "pass");
  EXPECT_EQ(noted->rows[2][1], "pass");
  // No run judged: no table.
  for (RunRecord& r : records) r.summary = nlohmann::json::object();
  EXPECT_FALSE(passFailTable(plan, records).has_value());
}

}  // namespace
}  // namespace ridersim::study

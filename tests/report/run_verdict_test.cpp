// The run's verdict from hand-written summaries: each outcome reads as it should, only the acting
// detectors explain a miss, and a summary without the keys of a stage the run did not reach (a
// fall before any stop, no safety section) gives no invented finding.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "report/run_verdict.h"

namespace ridersim::report {
namespace {

using nlohmann::json;

json detectors(double absolutePeak, double relativePeak, bool relativeWouldFire) {
  return {{"absolute", {{"peak_N", absolutePeak}, {"threshold_N", 150.0}, {"would_fire", absolutePeak >= 150}}},
          {"relative",
           {{"peak_share_of_standing", relativePeak}, {"threshold_share_of_standing", 0.2},
            {"would_fire", relativeWouldFire}, {"would_fire_time_s", 12.271}}},
          {"rate", {{"peak_N_per_s", 900.0}, {"threshold_N_per_s", 1500.0}, {"would_fire", false}}}};
}

json caughtSummary() {
  return {{"scenario", "D"}, {"status", "complete"}, {"end_time_s", 18.0}, {"message", ""},
          {"safety",
           {{"enabled", true}, {"triggered", true}, {"trigger_time_s", 12.2704}, {"trigger_event", "safety_trigger_platform_force"},
            {"trigger_value", 151.91}, {"peak_platform_force_rise_N", 248.68}, {"detectors", {"absolute"}},
            {"panic_detectors", detectors(151.91, 0.228, true)}, {"braking_start_time_s", 12.271},
            {"braking_deceleration_m_per_s2", 1.0}, {"max_abs_pitch_while_braking_deg", 12.096},
            {"max_braking_pitch_deg", 20.0}, {"braking_pitch_within_limit", true}, {"stopped", true},
            {"stop_time_s", 15.717}, {"stopping_distance_m", 1.8429}, {"held", true},
            {"first_rest", {{"time_s", 14.536}, {"roll_back_m", 0.054}}}}},
          {"peaks", {{"max_abs_pitch_deg", 12.096}, {"max_abs_motor_torque_Nm", 2.666}}}};
}

std::string finding(const RunVerdict& v, const std::string& label) {
  for (const auto& [l, text] : v.findings)
    if (l == label) return text;
  return "<none>";
}

TEST(RunVerdict, ACaughtCrouchSaysWhenByWhichDetectorAndByHowMuch) {
  const RunVerdict v = verdictOf(caughtSummary());
  EXPECT_EQ(v.headline, "D: complete, 18.000 s simulated");
  EXPECT_TRUE(v.triggered);
  EXPECT_FALSE(v.fell);
  EXPECT_EQ(finding(v, "safety"),
            "TRIGGERED at 12.270 s by the platform-force rise (151.9 N over the 150 N threshold); peak rise 248.7 N");
  EXPECT_EQ(finding(v, "braking"), "from 12.271 s at 1 m/s²; pitch up to 12.1° against the 20° limit: within it");
  EXPECT_EQ(finding(v, "stop"), "at 15.717 s, 1.84 m after the trigger; first at rest at 14.536 s, rolled back 5.4 cm from there; held");
  EXPECT_EQ(finding(v, "fell"), "no");
  EXPECT_EQ(finding(v, "peaks"), "pitch 12.1°, motor torque 2.67 N·m");
}

// After a dismount the product controller stops the vehicle alone on its planned tilt, not at the
// safety section's deceleration, and then cuts the drive: the verdict says so.
TEST(RunVerdict, ARiderlessStopReadsAsThePlannedTiltAndTheDriveCutIsSaid) {
  json s = caughtSummary();
  s["safety"]["trigger_event"] = "rider_absent";
  s["scenario_settings"] = {{"controller", {{"mode", "product"}}}};
  s["homologation"] = {{"drive_cut_after_last_foot_s", 0.854}};
  const RunVerdict v = verdictOf(s);
  EXPECT_EQ(finding(v, "braking"),
            "from 12.271 s on the riderless stop's planned tilt; pitch up to 12.1° against the 20° limit: within it");
  EXPECT_EQ(finding(v, "stop"), "at 15.717 s, 1.84 m after the trigger; first at rest at 14.536 s, rolled back 5.4 cm "
                                "from there; motors off 0.854 s after the last foot; held");
  // The paper's controller brakes a riderless vehicle at the section's deceleration.
  s["scenario_settings"]["controller"]["mode"] = "paper";
  EXPECT_EQ(finding(verdictOf(s), "braking"), "from 12.271 s at 1 m/s²; pitch up to 12.1° against the 20° limit: within it");
}

TEST(RunVerdict, AMissIsExplainedByTheActingDetectorsAloneAndTheWatchedOnesAreListedApart) {
  json s = caughtSummary();
  s["safety"]["triggered"] = false;
  s["safety"]["panic_detectors"] = detectors(125.7, 0.31, true);
  const RunVerdict v = verdictOf(s);
  EXPECT_FALSE(v.triggered);
  EXPECT_EQ(finding(v, "safety"), "NOT triggered (absolute: peak rise 125.7 N against 150 N)");
  EXPECT_EQ(finding(v, "watched"), "relative would have fired at 12.271 s (not acting detectors)");
  EXPECT_EQ(finding(v, "braking"), "<none>");
  EXPECT_EQ(finding(v, "stop"), "<none>");
  EXPECT_EQ(finding(v, "gated"), "<none>");
}

// An acting detector that tripped and did not brake was held by the product controller's obstacle
// gate: the verdict says when, and that it read an obstacle.
TEST(RunVerdict, ATripTheObstacleGateHeldIsSaidApartFromAMiss) {
  json s = caughtSummary();
  s["safety"]["triggered"] = false;
  s["safety"]["panic_detectors"] = detectors(2367.07, 0.1, false);
  s["safety"]["panic_detectors"]["absolute"]["would_fire_time_s"] = 3.67171;
  const RunVerdict v = verdictOf(s);
  EXPECT_EQ(finding(v, "safety"), "NOT triggered (absolute: peak rise 2367.1 N against 150 N)");
  EXPECT_EQ(finding(v, "gated"), "absolute tripped at 3.672 s, held by the obstacle gate (a wheel's transient or "
                                 "the base's jolt: an obstacle, not a crouch)");
  EXPECT_EQ(finding(v, "watched"), "<none>");
}

TEST(RunVerdict, AFallSaysWhenAndWhyAndABrakingBeyondItsLimitSaysSo) {
  json s = caughtSummary();
  s["status"] = "fell";
  s["end_time_s"] = 4.658;
  s["message"] = "chassis pitch 45.2° is beyond the 45° fall limit";
  s["safety"]["braking_pitch_within_limit"] = false;
  s["safety"]["stopped"] = false;
  const RunVerdict v = verdictOf(s);
  EXPECT_TRUE(v.fell);
  EXPECT_EQ(finding(v, "fell"), "YES at 4.658 s: chassis pitch 45.2° is beyond the 45° fall limit");
  EXPECT_NE(finding(v, "braking").find("BEYOND it"), std::string::npos);
  EXPECT_EQ(finding(v, "stop"), "the vehicle did NOT come to rest");
}

TEST(RunVerdict, ADetectorThatIsOffAndASummaryWithoutSectionsGiveNoInventedFindings) {
  json s = caughtSummary();
  s["safety"] = {{"enabled", false}};
  EXPECT_EQ(finding(verdictOf(s), "safety"), "detector off");
  const RunVerdict bare = verdictOf(json{{"scenario", "X"}, {"status", "diverged"}, {"message", "the state is not finite"}});
  ASSERT_EQ(bare.findings.size(), 1u);
  EXPECT_EQ(finding(bare, "ended"), "the state is not finite");
  EXPECT_EQ(formatVerdict(bare), "X: diverged\n  ended:   the state is not finite\n");
}

json limits() {
  return {{"landed_load_share", 0.02}, {"landing_settle_s", 0.1}, {"max_distance_from_rest_m", 0.02},
          {"max_drive_cut_s", 1.0}, {"max_slip_after_landing_m_per_s", 0.3}, {"max_slip_m_per_s", 0.5}};
}

TEST(RunVerdict, ATypeApprovalElementSaysPassedOrFailedWithWhatFailedAndEachMeasureAgainstItsLimit) {
  json s = caughtSummary();
  s["homologation"] = {{"passed", false}, {"failures", {"fell", "slip", "slip after landing"}}, {"limits", limits()},
                       {"max_slip_m_s", 0.809}, {"max_slip_after_landing_m_s", 0.88}, {"max_braking_slip_m_s", nullptr},
                       {"last_foot_off_s", nullptr}, {"drive_cut_after_last_foot_s", nullptr}};
  EXPECT_EQ(finding(verdictOf(s), "track"),
            "FAILED the type-approval element (fell, slip, slip after landing): slip 0.809 m/s against 0.5; "
            "after landing 0.880 m/s against 0.3");
  s["homologation"] = {{"passed", true}, {"failures", json::array()}, {"limits", limits()}, {"max_slip_m_s", 0.376}};
  EXPECT_EQ(finding(verdictOf(s), "track"), "PASSED the type-approval element: slip 0.376 m/s against 0.5");
}

TEST(RunVerdict, ADismountElementReportsTheDriveCutTheDistanceFromRestAndSaturation) {
  json s = caughtSummary();
  s["homologation"] = {{"passed", false}, {"failures", {"drive not cut", "moved after the stop"}}, {"limits", limits()},
                       {"max_slip_m_s", 0.012}, {"last_foot_off_s", 0.8}, {"drive_cut_after_last_foot_s", 1.31},
                       {"max_distance_from_first_rest_m", 0.033}, {"motor_saturated_share_before_rider_absent", 0.0}};
  EXPECT_EQ(finding(verdictOf(s), "track"),
            "FAILED the type-approval element (drive not cut, moved after the stop): slip 0.012 m/s against 0.5; "
            "drive cut 1.310 s after the last foot against 1 s; 3.3 cm from the first rest against 2 cm; "
            "motors saturated in 0 % of the samples before rider_absent");
  s["safety"]["trigger_event"] = "rider_absent";
  EXPECT_EQ(finding(verdictOf(s), "safety").rfind("TRIGGERED at 12.270 s by the rider detection (rider_absent: no foot", 0), 0u);
  s["homologation"]["drive_cut_after_last_foot_s"] = nullptr;
  EXPECT_NE(finding(verdictOf(s), "track").find("drive never cut after the last foot"), std::string::npos);
  EXPECT_EQ(finding(verdictOf(caughtSummary()), "track"), "<none>") << "a scenario not judged as an element gets no track line";
}

}  // namespace
}  // namespace ridersim::report

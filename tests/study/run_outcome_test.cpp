// What a study says its runs came to: the outcome of each run from its record and what the study
// expects, the counts a person reads first, the labels of the plots' axes and the command that makes
// a run alone.

#include <gtest/gtest.h>

#include "study/run_outcome.h"
#include "study/study_plan.h"
#include "study/study_plots.h"

namespace ridersim::study {
namespace {

/// A completed run with the safety detector `enabled`, having fired or not.
RunRecord completed(bool enabled, bool triggered) {
  RunRecord r;
  r.id = "run-00001";
  r.status = sim::RunStatus::Complete;
  r.summary = {{"status", "complete"}, {"safety", {{"enabled", enabled}, {"triggered", triggered}}}};
  return r;
}

TEST(RunOutcome, ATriggerIsACatchOrAFalseAlarmAndNoTriggerAMissOrACompleteRunAsTheStudyExpects) {
  EXPECT_EQ(outcomeOf(completed(true, true), true), RunOutcome::Triggered);
  EXPECT_EQ(outcomeOf(completed(true, false), true), RunOutcome::Missed);
  EXPECT_EQ(outcomeOf(completed(true, true), false), RunOutcome::FalseAlarm);
  EXPECT_EQ(outcomeOf(completed(true, false), false), RunOutcome::Complete);
  // A study that says nothing: what the detector did, and no judgement.
  EXPECT_EQ(outcomeOf(completed(true, true), std::nullopt), RunOutcome::Triggered);
  EXPECT_EQ(outcomeOf(completed(true, false), std::nullopt), RunOutcome::NotTriggered);
  // The detector off: nothing could fire, and nothing was missed.
  EXPECT_EQ(outcomeOf(completed(false, false), true), RunOutcome::Complete);
}

TEST(RunOutcome, AFallBadInputAndAFailedSimulationAreTheirOwnOutcomesWhateverTheDetectorDid) {
  RunRecord fell = completed(true, true);
  fell.status = sim::RunStatus::Fell;
  EXPECT_EQ(outcomeOf(fell, true), RunOutcome::Fell);
  RunRecord diverged = completed(true, false);
  diverged.status = sim::RunStatus::Diverged;
  EXPECT_EQ(outcomeOf(diverged, true), RunOutcome::Failed);
  RunRecord refused;
  refused.failure = RunFailure::BadInput;
  EXPECT_EQ(outcomeOf(refused, true), RunOutcome::BadInput);
  RunRecord crashed;
  crashed.failure = RunFailure::Crashed;
  EXPECT_EQ(outcomeOf(crashed, true), RunOutcome::Failed);
}

TEST(RunOutcome, TheCountsLineNamesWhatOccurredAndAlwaysFallsAndFailures) {
  const std::vector<RunOutcome> outcomes{RunOutcome::Triggered, RunOutcome::Missed, RunOutcome::Triggered};
  EXPECT_EQ(countsLine(outcomeCounts(outcomes)), "2 triggered, 1 missed, 0 fell, 0 failed");
  EXPECT_EQ(countsLine(outcomeCounts({RunOutcome::FalseAlarm, RunOutcome::Fell})), "1 false alarm, 1 fell, 0 failed");
}

TEST(StudyPlots, AxesAreLabelledInWordsWithTheirUnits) {
  EXPECT_EQ(axisLabel("subject.mass_kg"), "subject mass [kg]");
  EXPECT_EQ(axisLabel("subject.height_m"), "subject height [m]");
  EXPECT_EQ(axisLabel("max_abs_wheel_slip_m_per_s"), "largest wheel slip [m/s]");
  EXPECT_EQ(axisLabel("disturbance_peak_speed_change_m_per_s"), "disturbance peak speed change [m/s]");
  EXPECT_EQ(axisLabel("rate_peak_N_per_s"), "rate detector: peak force rate [N/s]");
  EXPECT_EQ(axisLabel("driver.damping_scale"), "driver damping scale");
}

TEST(ReproduceCommand, EveryOverrideIsOneShellWordAndTheScenarioIsAbsolute) {
  EXPECT_EQ(shellWord("subject.mass_kg=45"), "subject.mass_kg=45");
  EXPECT_EQ(shellWord("outputs.snapshots.times_s=[]"), "'outputs.snapshots.times_s=[]'");
  EXPECT_EQ(shellWord("case=it's"), "'case=it'\\''s'");
  PlannedRun run;
  run.scenarioFile = "/data/scenarios/../scenarios/D.yaml";
  run.overrides = {{"subject.sex", "female"}, {"setpoint.speed", "[{hold: {duration_s: 0.5}}]"}};
  EXPECT_EQ(reproduceCommand(run),
            "ridersim run /data/scenarios/D.yaml --set subject.sex=female --set 'setpoint.speed=[{hold: {duration_s: 0.5}}]'");
}

}  // namespace
}  // namespace ridersim::study

// A rider who steps off (issue 13, rider detection; driver/step_off.h): the shipped step-off
// scenarios at standstill and at 1 m/s. The left foot and the hands leave at 0.5 s, the right foot at
// 0.8 s. The load cells must read nothing from each release on (they read the feet's mobilizer
// reactions: a foot still welded would go on carrying the rider), rider_foot_off must come 0.2 s after
// the first foot and rider_absent 0.3 s after the second, each within one controller sample, and the
// riderless vehicle must stop, hold within 5 cm for 2 s and stay upright.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <nlohmann/json.hpp>

#include "../support/prepared_run.h"
#include "sim_test_support.h"

namespace ridersim {
namespace {

/// The load cells at every controller sample: what the rider detection reads.
class CellProbe : public SimTK::PeriodicEventHandler {
 public:
  struct Sample {
    double time;
    double left, right;
  };
  CellProbe(const SimTK::MultibodySystem& system, const model::AttachedDriver& driver, double period,
            std::vector<Sample>& out)
      : SimTK::PeriodicEventHandler(period), system_(system), driver_(driver), out_(out) {}
  void handleEvent(SimTK::State& state, SimTK::Real, bool&) const override {
    system_.realize(state, SimTK::Stage::Acceleration);
    const model::ContactForces c = driver_.contactForces(state);
    out_.push_back({state.getTime(), c.cells[0].normal, c.cells[1].normal});
  }

 private:
  const SimTK::MultibodySystem& system_;
  const model::AttachedDriver& driver_;
  std::vector<Sample>& out_;
};

struct StepOffRun {
  std::unique_ptr<sim::PreparedRun> run;
  sim::SimulatedRun result;
  std::vector<CellProbe::Sample> cells;
};

StepOffRun runShipped(const std::string& name, const std::vector<scenario::ScenarioOverride>& overrides = {}) {
  StepOffRun r;
  r.run = test::prepareShipped(name, overrides);
  r.run->model.rig->system().addEventHandler(new CellProbe(r.run->model.rig->system(), *r.run->model.driver,
                                                           r.run->controllerSettings.period(), r.cells));
  r.result = sim::simulateRun(*r.run, {});
  return r;
}

const double kFirst = 0.5, kSecond = 0.8, kWarning = 0.2, kAbsent = 0.3, kThreshold = 50;

/// What every step-off run must show; returns the summary's safety block.
nlohmann::json checkStepOff(const StepOffRun& r) {
  EXPECT_EQ(r.result.status, sim::RunStatus::Complete) << r.result.message;
  const double period = r.run->controllerSettings.period();
  // Standing, each cell carries about half the rider; from its release on, nothing (no weld left): the
  // check that fails if a foot were not released, at the release's own sample (0 ms).
  double before = 0;
  for (const CellProbe::Sample& s : r.cells) {
    if (s.time < kFirst - 1e-9) before = s.left + s.right;
    if (s.time >= kFirst - 1e-9) EXPECT_LT(std::abs(s.left), 1e-6) << "left cell at t = " << s.time;
    if (s.time >= kSecond - 1e-9) EXPECT_LT(std::abs(s.right), 1e-6) << "right cell at t = " << s.time;
    // Between the feet, the right foot carries the rider (no ground under the left).
    if (s.time >= kFirst + 0.05 && s.time < kSecond - 1e-9) EXPECT_GT(s.right, kThreshold) << s.time;
  }
  EXPECT_GT(before, 600.0);  // a 70 kg rider standing (some of the weight on the hands)
  // The detection: a warning per foot 0.2 s after it left, rider_absent 0.3 s after the second foot.
  std::vector<double> warnings;
  for (const control::RunEvent& e : r.run->log->events())
    if (e.kind == RunEventKind::RiderFootOff) warnings.push_back(e.time);
  EXPECT_EQ(warnings.size(), 2u);
  if (warnings.size() == 2) {
    EXPECT_NEAR(warnings[0], kFirst + kWarning, period + 1e-9);
    EXPECT_NEAR(warnings[1], kSecond + kWarning, period + 1e-9);
  }
  const control::RunEvent* absent = r.run->log->first(RunEventKind::RiderAbsent);
  EXPECT_NE(absent, nullptr);
  if (absent) {
    EXPECT_NEAR(absent->time, kSecond + kAbsent, period + 1e-9);
    EXPECT_LT(absent->value, 1e-6);  // both cells' sum at the trip
  }
  const nlohmann::json& s = r.result.summary["safety"];
  EXPECT_TRUE(s["stopped"].get<bool>()) << s.dump(1);
  EXPECT_TRUE(s["held"].get<bool>()) << s.dump(1);
  EXPECT_LT(s["max_distance_from_stop_in_check_m"].get<double>(), 0.05);
  return s;
}

TEST(StepOff, AtStandstillTheCellsEmptyTheDetectionFiresAndTheVehicleHolds) {
  if (test::kSanitized) GTEST_SKIP() << "a 3.5 s closed-loop run of the segmented driver: the Release stage runs it";
  const StepOffRun r = runShipped("step-off-standstill");
  const nlohmann::json s = checkStepOff(r);
  // Nothing to brake from: the vehicle rests within a few centimetres of where the rider left it.
  EXPECT_LT(std::abs(s["stopping_distance_m"].get<double>()), 0.05) << s.dump(1);
  EXPECT_LT(r.result.summary["peaks"]["max_abs_pitch_deg"].get<double>(), 10.0);
}

TEST(StepOff, At1mpsTheVehicleBrakesByTheProfileAndHolds) {
  if (test::kSanitized) GTEST_SKIP() << "a 5.5 s closed-loop run of the segmented driver: the Release stage runs it";
  const StepOffRun r = runShipped("step-off-1mps");
  const nlohmann::json s = checkStepOff(r);
  // Hand calculation (brakingProfile, control/balance_controller.h): from v0 = 1 m/s at a = 1 m/s²
  // with the 3 s release, T = min(3, 2·v0/a) = 2 s: the whole braking eases off, the deceleration
  // falling linearly to zero; the reference runs v0·T - a·T²/3 = 0.667 m in 2 s.
  const double v0 = 1.0, a = 1.0, T = 2.0, reference = v0 * T - a * T * T / 3;
  EXPECT_NEAR(s["stopping_distance_m"].get<double>(), reference, 0.15) << s.dump(1);
  // The riderless vehicle (a tenth of the pitch inertia, its COM below the axle) swings forward while
  // braking: 17.4° measured, within the braking pitch limit of 20°.
  EXPECT_TRUE(s["braking_pitch_within_limit"].get<bool>()) << s.dump(1);
  EXPECT_LT(r.result.summary["peaks"]["max_abs_pitch_deg"].get<double>(), 20.0);
}

// The type-approval dismount at 1 m/s with the product controller (scenarios/homologation/
// dismount-1mps.yaml): the feet left one after the other, so rider_absent comes 50 ms after the
// second (stepped_off_time_s), and the vehicle alone follows its planned stop (control/riderless_stop.h),
// planned on the plant as built (the rotors' coupling of chassis and wheels): at rest (stopped) 0.82 s
// after the last foot (before the coupling: 1.03 s; main's braking through the riderless gains: 2.30 s),
// under the 30° forward pitch shutdown (28.3° at the 28° planned), no motor saturated before
// rider_absent, and the drive cut only once the chassis is upright and still (control/drive_cut.h).
struct Dismount1mps {
  explicit Dismount1mps(double massKg = 70)
      : r(runShipped("homologation/dismount-1mps", {{"subject.mass_kg", std::to_string(massKg)}})) {}
  StepOffRun r;
  const nlohmann::json& h() const { return r.result.summary["homologation"]; }
};

TEST(StepOff, At1mpsTheProductControllerStopsTheVehicleAloneAndCutsTheDriveOnlyUpright) {
  if (test::kSanitized) GTEST_SKIP() << "a 4 s closed-loop run of the segmented driver: the Release stage runs it";
  const Dismount1mps d;
  ASSERT_EQ(d.r.result.status, sim::RunStatus::Complete) << d.r.result.message;
  const control::RunEvent* absent = d.r.run->log->first(RunEventKind::RiderAbsent);
  ASSERT_NE(absent, nullptr);
  EXPECT_NEAR(absent->time, kSecond + 0.05, d.r.run->controllerSettings.period() + 1e-9);
  const control::RunEvent* stopped = d.r.run->log->first(RunEventKind::Stopped);
  ASSERT_NE(stopped, nullptr);
  EXPECT_LT(stopped->time - kSecond, 1.0);
  EXPECT_FALSE(d.h()["pitch_limit_shutdown"].get<bool>()) << d.h().dump(1);
  EXPECT_EQ(d.h()["motor_saturated_share_before_rider_absent"].get<double>(), 0) << d.h().dump(1);
  EXPECT_LT(d.h()["drive_cut_after_last_foot_s"].get<double>(), 1.5) << d.h().dump(1);
  EXPECT_LT(d.h()["max_distance_from_first_rest_m"].get<double>(), 0.04) << d.h().dump(1);
  EXPECT_LT(d.r.result.summary["peaks"]["max_abs_pitch_deg"].get<double>(), 30.0);
  // The stop is followed past the drive cut: the unpowered vehicle's hold is checked (the run goes on
  // 2.3 s after the stop, the check takes 2 s), and the safety summary's distance from the first rest
  // is the type-approval verdict's.
  const nlohmann::json& safety = d.r.result.summary["safety"];
  EXPECT_GE(safety["observed_after_stop_s"].get<double>(), safety["hold_check_s"].get<double>()) << safety.dump(1);
  EXPECT_TRUE(safety["held"].get<bool>()) << safety.dump(1);
  EXPECT_NEAR(safety["first_rest"]["max_distance_m"].get<double>(), d.h()["max_distance_from_first_rest_m"].get<double>(),
              1e-6);
}

// Issue 25's requirement for the dismount at 1 m/s: the verdict passes (drive cut within 1.0 s, within
// 2 cm of the first rest) at both ends of the type approval's 70–100 kg (0.82 s, 1.6 cm; 0.86 s,
// 1.6 cm, on the one-step return; half-way first, 100 kg drifted 2.6 cm). 115 kg and more are cut in
// time but drift 3.0–3.3 cm (src/control/README.md, "Drive cut after a dismount"). Two more 4 s runs
// (about 3.5 s of CPU each): the verdict as a whole, apart from the parts the test above bounds.
TEST(StepOff, At1mpsTheDriveIsCutWithinASecondAndTheVehicleStaysPut) {
  if (test::kSanitized) GTEST_SKIP() << "a 4 s closed-loop run of the segmented driver: the Release stage runs it";
  for (double mass : {70.0, 100.0}) {
    const Dismount1mps d(mass);
    EXPECT_TRUE(d.h()["passed"].get<bool>()) << mass << " kg: " << d.h().dump(1);
    EXPECT_LT(d.h()["drive_cut_after_last_foot_s"].get<double>(), 1.0) << mass;
    EXPECT_LT(d.h()["max_distance_from_first_rest_m"].get<double>(), 0.02) << mass;
  }
}

}  // namespace
}  // namespace ridersim

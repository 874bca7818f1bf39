// Disturbances (issue 15; model/disturbance_spec.h): a push on the rider's back at standstill
// (scenarios/I-push-standstill.yaml) is rejected, the vehicle rolls and comes back to rest; the
// response grows with the push; the recorded force carries the impulse the scenario states; a payload
// changes the mass and the planar model the controller is designed on as the hand calculation says;
// bad disturbance blocks are refused at their key.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../support/prepared_run.h"
#include "core/diagnostics.h"
#include "scenario/scenario_loader.h"
#include "sim_test_support.h"

namespace ridersim {
namespace {

constexpr const char* kStandstill = "I-push-standstill";

struct PushRun {
  std::unique_ptr<sim::PreparedRun> run;
  sim::SimulatedRun result;
  sim::RunTraces traces;
};

/// The standstill push scenario with `overrides`, simulated with every table kept.
std::unique_ptr<PushRun> simulatePush(const std::vector<scenario::ScenarioOverride>& overrides) {
  auto r = std::make_unique<PushRun>();
  r->run = test::prepareShipped(kStandstill, overrides);
  sim::SimulateOptions options;
  options.observer = &r->traces;
  r->result = sim::simulateRun(*r->run, options);
  EXPECT_EQ(r->result.status, sim::RunStatus::Complete) << r->result.message;
  return r;
}

const nlohmann::json& firstForce(const PushRun& r) { return r.result.summary.at("disturbances").at("forces").at(0); }

std::vector<double> column(const sim::Table& t, const std::string& name) {
  std::size_t k = 0;
  while (k < t.columns.size() && t.columns[k] != name) ++k;
  EXPECT_LT(k, t.columns.size()) << "no column " << name;
  std::vector<double> out;
  if (k == t.columns.size()) return out;
  for (const std::vector<double>& row : t.rows) out.push_back(row.at(k));
  return out;
}

/// The trapezoidal integral of `y` over `t`.
double integral(const std::vector<double>& t, const std::vector<double>& y) {
  double sum = 0;
  for (std::size_t i = 1; i < t.size(); ++i) sum += 0.5 * (y[i] + y[i - 1]) * (t[i] - t[i - 1]);
  return sum;
}

TEST(Disturbance, APushAtStandstillIsRejectedAndTheVehicleComesBackToRest) {
  if (test::kSanitized) GTEST_SKIP() << "a whole run: Release stage";
  const auto r = simulatePush({});
  const nlohmann::json& push = firstForce(*r);
  const nlohmann::json& response = push.at("response");
  // The vehicle rolls forward under the push to keep its balance (travel of centimetres, not nothing)...
  EXPECT_GT(response.at("travel_m").get<double>(), 0.02);
  EXPECT_GT(response.at("peak_pitch_change_deg").get<double>(), 0.2);
  // ... stays well inside the safety limits (no trigger: a push is not a panic) ...
  EXPECT_FALSE(r->result.summary.at("safety").at("triggered").get<bool>());
  EXPECT_LT(response.at("peak_pitch_change_deg").get<double>(), 10.0);
  // ... and comes back to rest within 5 s of the push's start (4.3 s measured: the rider's lightly
  // damped passive mode, not the balance loop, sets it; src/model/README.md, "Disturbances"), back where its
  // position reference is.
  ASSERT_TRUE(response.at("settled").get<bool>());
  EXPECT_LT(response.at("settling_time_s").get<double>(), 5.0);
  EXPECT_LT(std::abs(response.at("final_offset_m").get<double>()), 0.01);
  // The wheels must at least take the push's momentum, J over the whole mass (0.20 m/s); a push high on
  // the back also tips the body forward, and catching that takes more (the planar model with the same
  // gains and the push 1.3 m above the axle: 1.35 m/s; measured 1.22 m/s), but not ten times more.
  const double estimate = push.at("hand_estimate_speed_change_m_per_s").get<double>();
  const double peak = response.at("peak_speed_change_m_per_s").get<double>();
  EXPECT_GT(peak, estimate);
  EXPECT_LT(peak, 10.0 * estimate);

  // The recorded force carries the scenario's impulse, 100 N × 0.2 s (model/force_pulse.h), and the
  // events bracket it: start at 1 s, end at 1 + 0.2 + 0.02 s.
  const std::vector<double> t = column(r->traces.timeseries, "time_s");
  const std::vector<double> f = column(r->traces.timeseries, "disturbance_force_N");
  EXPECT_NEAR(integral(t, f), 20.0, 0.02);
  EXPECT_DOUBLE_EQ(push.at("impulse_N_s").get<double>(), 20.0);
  const std::vector<double> fx = column(r->traces.timeseries, "disturbance_force_x_N");
  EXPECT_NEAR(integral(t, fx), 20.0, 0.02);  // forward, horizontal: all of it along x
  std::vector<double> starts, ends;
  for (const control::RunEvent& e : r->run->log->events()) {
    if (e.kind == RunEventKind::DisturbanceStart) starts.push_back(e.time);
    if (e.kind == RunEventKind::DisturbanceEnd) ends.push_back(e.time);
  }
  ASSERT_EQ(starts.size(), 1u);
  ASSERT_EQ(ends.size(), 1u);
  EXPECT_NEAR(starts[0], 1.0, 1e-9);
  EXPECT_NEAR(ends[0], 1.22, 1e-9);
}

TEST(Disturbance, PeakPitchAndTravelGrowWithThePush) {
  if (test::kSanitized) GTEST_SKIP() << "whole runs: Release stage";
  double lastPitch = 0, lastTravel = 0;
  for (double force : {50.0, 100.0, 200.0}) {
    // Shortened: the peaks come within the first second after the push.
    const auto r = simulatePush({{"duration_s", "2.5"}, {"disturbances[0].push.force_N", std::to_string(force)}});
    const nlohmann::json& response = firstForce(*r).at("response");
    const double pitch = response.at("peak_pitch_change_deg").get<double>();
    const double travel = response.at("travel_m").get<double>();
    EXPECT_GT(pitch, lastPitch * 1.3) << force << " N";
    EXPECT_GT(travel, lastTravel * 1.3) << force << " N";
    lastPitch = pitch;
    lastTravel = travel;
  }
}

/// A prepared run (no simulation) of the standstill push scenario with its disturbances replaced.
std::unique_ptr<sim::PreparedRun> prepareWith(const std::string& disturbances) {
  return test::prepareShipped(kStandstill, {{"disturbances", disturbances}});
}

TEST(Disturbance, APayloadChangesTheMassAndThePlanarModelAsTheHandCalculationSays) {
  const double m = 5, y = 0.9;  // a 5 kg load on the chassis, on the axle's vertical, 0.9 m above it
  const auto base = test::prepareShipped(kStandstill);  // its push changes no mass
  const auto loaded = prepareWith(
      "[{payload: {mass_kg: 5, attached_to: chassis, position_m: [0, 0.9, 0]}}]");
  EXPECT_NEAR(loaded->totalMass - base->totalMass, m, 1e-9);
  const control::PlanarParameters& p = base->planar;
  const control::PlanarParameters& q = loaded->planar;
  // The payload pitches with the chassis: it is part of the lumped body (M, l, J), not of the wheels.
  EXPECT_NEAR(q.bodyMass, p.bodyMass + m, 1e-9);
  const double l = (p.bodyMass * p.comHeight + m * y) / (p.bodyMass + m);
  EXPECT_NEAR(q.comHeight, l, 1e-9);
  // Parallel axes about the new COM. The base body's COM may sit off the axle's vertical by a few
  // millimetres (the rider is balanced over the feet); that adds x_c²·M·m/(M + m), about 2e-4 kg·m²
  // for x_c = 5 mm: the tolerance.
  const double J = p.bodyInertia + p.bodyMass * (p.comHeight - l) * (p.comHeight - l) + m * (y - l) * (y - l);
  EXPECT_NEAR(q.bodyInertia, J, 2e-4);
  EXPECT_DOUBLE_EQ(q.wheelMass, p.wheelMass);
  // The design sees it: different gains for the heavier, higher body.
  EXPECT_NE(loaded->gains.designed[0], base->gains.designed[0]);

  // A backpack on the torso is the driver's load: the whole mass and the lumped body grow by it too.
  const auto backpack = prepareWith("[{payload: {mass_kg: 5, attached_to: Torso, position_m: [-0.15, 0.2, 0]}}]");
  EXPECT_NEAR(backpack->totalMass - base->totalMass, m, 1e-9);
  EXPECT_NEAR(backpack->planar.bodyMass, p.bodyMass + m, 1e-9);
  EXPECT_GT(backpack->planar.comHeight, p.comHeight);
}

/// The error diagnostics of the standstill scenario with `overrides`.
std::vector<Diagnostic> errorsWith(const std::vector<scenario::ScenarioOverride>& overrides) {
  try {
    scenario::loadScenario(dataPath(std::string("scenarios/") + kStandstill + ".yaml"), overrides);
  } catch (const InputError& e) {
    return e.diagnostics();
  }
  return {};
}

void expectError(const std::string& disturbances, const std::string& key, const std::string& message) {
  const std::vector<Diagnostic> errors = errorsWith({{"disturbances", disturbances}});
  bool found = false;
  for (const Diagnostic& d : errors) found = found || (d.key == key && d.message.find(message) != std::string::npos);
  EXPECT_TRUE(found) << disturbances << ": expected " << key << ": " << message;
  for (const Diagnostic& d : errors) EXPECT_FALSE(d.file.empty()) << d.format();
}

TEST(Disturbance, BadDisturbancesAreRefusedAtTheirKey) {
  expectError("[{push: {force_N: -100, duration_s: 0.2, start_s: 1}}]", "disturbances[0].push.force_N",
              "expected a number in [0.1, 10000]");
  expectError("[{push: {force_N: 100, duration_s: 0.2, start_s: 1, edge_s: 0.3}}]", "disturbances[0].push.edge_s",
              "the edges must fit in the push");
  expectError("[{push: {force_N: 100, duration_s: 0.2, start_s: 7}}]", "disturbances[0].push.start_s",
              "must begin before the run ends");
  expectError("[{push: {force_N: 100, duration_s: 0.2, start_s: 1, segment: Tail}}]", "disturbances[0].push.segment",
              "expected a segment of the driver");
  expectError("[{push: {force_N: 100, duration_s: 0.2, start_s: 1, direction: up}}]",
              "disturbances[0].push.direction", "expected forward, backward, left, right");
  expectError("[{push: {force_N: 100, duration_s: 0.2, start_s: 1, direction: [0, 0, 0]}}]",
              "disturbances[0].push.direction", "has no length");
  expectError("[{gust: {force_N: 30, start_s: 1, rise_s: 0.5, fall_s: 0.5}}]", "disturbances[0].gust.hold_s",
              "");
  expectError("[{payload: {mass_kg: 5, attached_to: roof}}]", "disturbances[0].payload.attached_to",
              "expected chassis, handlebar or a segment");
  expectError("[{payload: {mass_kg: 0, attached_to: chassis}}]", "disturbances[0].payload.mass_kg",
              "expected a number in [0.01, 200]");
  expectError("[{shove: {force_N: 100}}]", "disturbances[0].shove", "");
  // A rigid driver has no segments to push.
  const std::vector<Diagnostic> rigid =
      errorsWith({{"driver", "{model: rigid}"}, {"disturbances", "[{push: {force_N: 100, duration_s: 0.2, start_s: 1}}]"}});
  ASSERT_FALSE(rigid.empty());
  EXPECT_NE(rigid.front().message.find("rigid driver"), std::string::npos) << rigid.front().format();
}

TEST(Disturbance, ALandmarkTheSegmentDoesNotHaveIsAnErrorAtItsKey) {
  try {
    prepareWith("[{push: {force_N: 100, duration_s: 0.2, start_s: 1, point: knee}}]");
    ADD_FAILURE() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().front().key, "disturbances[0].push.point");
    EXPECT_NE(e.diagnostics().front().message.find("Torso has no point 'knee'"), std::string::npos)
        << e.diagnostics().front().format();
  }
}

}  // namespace
}  // namespace ridersim

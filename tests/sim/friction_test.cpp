// Braking and accelerating on lowered friction (ground/ground_spec.h friction zones, the zone's law in
// vehicle/tire_force.cpp), against what the physics says:
// - Below the adhesion limit the controller sets the deceleration, so the stopping distance does not
//   depend on mu: v²/(2a) plus the controller's lag, the same on dry asphalt and on a wet road. The
//   braking force is the same too, so the share of the grip it uses grows as 1/mu, and the wheels
//   slip a little more.
// - Beyond it (here at mu 0.2, where the controller's braking transient asks more than mu·F_z) the
//   wheels spin up past the friction peak, and the paper's controller, which reads the wheels' speed
//   as the vehicle's, has no traction control to bring them back: the vehicle does not stop.
// - A patch under one wheel only makes the vehicle yaw toward it once that wheel slips; the same patch
//   under both wheels does not.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/paths.h"
#include "outputs/single_run.h"
#include "scenario/scenario_loader.h"
#include "sim_test_support.h"

namespace ridersim {
namespace {

using test::CsvTable;

/// A ground file beside the run's `folder` with one friction zone (mu_d in the tire set's proportion).
std::string frictionGround(const std::string& folder, double mu, bool rightWheelOnly) {
  const std::string file = folder + ".ground.yaml";
  std::ofstream out(file);
  out << "name: mu " << mu << "\nfriction_zones:\n  - {name: patch, x_m: [-100, 100]"
      << (rightWheelOnly ? ", z_m: [0, 2]" : "") << ", mu_static: " << mu << ", mu_dynamic: " << mu * 0.75 / 0.95
      << "}\n";
  return file;
}

struct Ride {
  nlohmann::json summary;
  std::string folder;
};

/// Scenario H's rider and vehicle, safety off, on `mu` with the given speed set-point.
Ride rideOnFriction(double mu, bool rightWheelOnly, const std::string& speed, double duration, const std::string& tag) {
  Ride r;
  r.folder = test::freshFolder("friction_" + tag);
  const scenario::Scenario sc = scenario::loadScenario(dataPath("scenarios/H-wet-patch.yaml"),
                                   {{"ground", frictionGround(r.folder, mu, rightWheelOnly)},
                                    {"safety.enabled", "false"},
                                    {"setpoint.speed", speed},
                                    {"duration_s", std::to_string(duration)},
                                    {"outputs.plots", "false"}})
                          .scenario;
  outputs::RunOptions options;
  options.outputFolder = r.folder;
  r.summary = outputs::runScenario(sc, options).summary;
  return r;
}

// Up to 2 m/s gently, hold, then brake at 1 m/s² from t = 7 s.
constexpr double kBrakeStart = 7.0, kDeceleration = 1.0;
const char* const kBraking =
    "[{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 2.0, rate_m_per_s2: 0.5}}, {hold: {duration_s: 2.5}},"
    " {ramp: {to_m_per_s: 0, rate_m_per_s2: 1.0}}]";

struct Stop {
  double speed = 0, distance = 0;  ///< at the start of the braking [m/s]; from there to the furthest point [m]
};

Stop stopOf(const Ride& r) {
  const CsvTable t(r.folder + "/timeseries.csv");
  const std::vector<double> time = t.column("time_s"), x = t.column("x_m"), v = t.column("speed_m_s");
  Stop s;
  double x0 = 0, furthest = -1e300;
  bool started = false;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] < kBrakeStart) continue;
    if (!started) {
      started = true;
      x0 = x[i];
      s.speed = v[i];
    }
    furthest = std::max(furthest, x[i]);
  }
  s.distance = furthest - x0;
  return s;
}

TEST(Friction, BelowTheAdhesionLimitTheStopIsTheSameOnAWetRoadAndTheGripUsedGrowsAsOneOverMu) {
  if (test::kSanitized) GTEST_SKIP() << "whole runs: Release stage";
  const double mus[] = {0.95, 0.6, 0.4};
  double distance[3], use[3], slip[3];
  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE(mus[k]);
    const Ride r = rideOnFriction(mus[k], false, kBraking, 11, "brake_" + std::to_string(k));
    ASSERT_EQ(r.summary["status"], "complete");
    const Stop s = stopOf(r);
    distance[k] = s.distance;
    use[k] = r.summary["peaks"]["max_friction_use"];
    slip[k] = r.summary["peaks"]["max_abs_wheel_slip_m_s"];
    // v²/(2a), plus the controller's lag behind its set-point (about 0.15 s at 2 m/s).
    const double hand = s.speed * s.speed / (2 * kDeceleration);
    EXPECT_GT(s.distance, hand);
    EXPECT_LT(s.distance, 1.25 * hand);
    EXPECT_LT(use[k], 0.9);
  }
  for (int k = 1; k < 3; ++k) {
    EXPECT_NEAR(distance[k], distance[0], 0.01 * distance[0]) << mus[k];
    EXPECT_NEAR(use[k] * mus[k], use[0] * mus[0], 0.03 * use[0] * mus[0]) << mus[k];  // the same force
    EXPECT_GT(slip[k], slip[k - 1]) << mus[k];
  }
}

TEST(Friction, BeyondTheAdhesionLimitTheWheelsSpinAndTheVehicleDoesNotStop) {
  if (test::kSanitized) GTEST_SKIP() << "a whole run: Release stage";
  const Ride r = rideOnFriction(0.2, false, kBraking, 11, "brake_ice");
  EXPECT_EQ(r.summary["status"], "fell");
  // Saturated: the regularised law reaches mu·F_z only asymptotically in the slip speed (0.990 with
  // the passive rider, 0.9897 with the active one).
  EXPECT_GT(double(r.summary["peaks"]["max_friction_use"]), 0.98);
  EXPECT_GT(double(r.summary["peaks"]["max_abs_wheel_slip_m_s"]), 1.0);  // a wheel spinning, not rolling
}

TEST(Friction, APatchUnderOneWheelYawsTheVehicleTowardItAndUnderBothItDoesNot) {
  if (test::kSanitized) GTEST_SKIP() << "whole runs: Release stage";
  const char* accelerate = "[{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 2.5, rate_m_per_s2: 1.0}}]";
  const Ride one = rideOnFriction(0.25, true, accelerate, 4, "yaw_one");
  const Ride both = rideOnFriction(0.25, false, accelerate, 4, "yaw_both");
  const std::vector<double> yaw = CsvTable(one.folder + "/timeseries.csv").column("yaw_deg");
  // The right wheel slips while the left grips: the left pushes ahead and the vehicle turns right
  // (yaw is positive turning left).
  EXPECT_GT(double(one.summary["peaks"]["max_abs_yaw_deg"]), 10.0);
  EXPECT_LT(*std::min_element(yaw.begin(), yaw.end()), -10.0);
  EXPECT_LT(double(both.summary["peaks"]["max_abs_yaw_deg"]), 0.1);
}

}  // namespace
}  // namespace ridersim

// The brush tire (vehicle/tire_brush.h, tire set `brush`) in whole runs, against what a tire with a
// spring must do:
// - Scenario A's peak wheel torque tends to that of a rigid tire (an independent integration of the
//   planar vehicle: lumped chassis and rigid driver, wheels rolling without slip, the rotors through
//   the gear, the tires' rolling resistance, under the same sampled state feedback, gains and
//   set-point as the run) as the slip
//   stiffness grows, and a stiff brush's peak hardly moves when its slip stiffness or longitudinal
//   relaxation length is halved or doubled. The cited tire is not stiff enough for that (see the test).
//   Under the product controller, whose ground-speed estimate takes out the slip the tyre needs for
//   the motor's force, the cited tire is: within 10 % of the rigid tire's, C_kappa or sigma_kappa
//   halved or doubled, on the profile as written and on the S-curve the product controller follows
//   as shipped (the rigid tire then follows it too).
// - Parked on a 10 % grade with the controller holding position, the vehicle does not creep: the
//   brush's deflection is a spring at standstill, under either controller. The paper's
//   velocity-regularised law creeps, under either controller.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "control/product_settings.h"
#include "core/paths.h"
#include "outputs/single_run.h"
#include "scenario/scenario_loader.h"
#include "sim_test_support.h"
#include "vehicle/vehicle_loader.h"

namespace ridersim {
namespace {

using test::CsvTable;

/// The shipped vehicle file with more brush sets: the shipped `brush` set with its slip stiffness per
/// load and longitudinal relaxation length replaced, one set per (name, C_kappa/F_z, sigma_kappa [m]).
struct BrushVariant {
  std::string name;
  double slipStiffness, relaxation;
};

std::string vehicleWithBrushVariants(const std::string& folder, const std::vector<BrushVariant>& variants) {
  const std::string file = folder + ".vehicle.yaml";
  std::ofstream out(file);
  out << test::readAll(dataPath("bodies/vehicle.yaml"));
  const vehicle::TireSpec& b = vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml")).spec.tireSet("brush");
  for (const BrushVariant& v : variants)
    out << "    " << v.name << ":\n      model: brush\n      vertical_stiffness_N_per_mm: 206\n"
        << "      vertical_exponent: 1.1\n      vertical_damping_Ns_per_mm: 2.06\n"
        << "      mu_static: " << b.muStatic << "\n      rolling_resistance: " << b.rollingResistance
        << "\n      standstill_speed_mm_per_s: " << b.standstillSpeed * 1000
        << "\n      rolling_standstill_speed_mm_per_s: " << b.rollingStandstillSpeed * 1000
        << "\n      cornering_stiffness_per_load_per_rad: " << b.corneringStiffnessPerLoad
        << "\n      slip_stiffness_per_load: " << v.slipStiffness
        << "\n      lateral_relaxation_length_mm: " << b.lateralRelaxation * 1000
        << "\n      longitudinal_relaxation_length_mm: " << v.relaxation * 1000
        << "\n      contact_damping_per_load_s_per_m: " << b.contactDampingPerLoad << "\n";
  return file;
}

struct Ride {
  nlohmann::json summary;
  std::string folder;
};

Ride runScenario(const std::string& file, std::vector<scenario::ScenarioOverride> sets, const std::string& tag) {
  Ride r;
  r.folder = test::freshFolder("brush_" + tag);
  sets.push_back({"outputs.plots", "false"});
  sets.push_back({"outputs.snapshots.times_s", "[]"});
  const scenario::Scenario sc = scenario::loadScenario(dataPath(file), sets).scenario;
  outputs::RunOptions options;
  options.outputFolder = r.folder;
  const outputs::RunResult result = outputs::runScenario(sc, options);
  EXPECT_EQ(result.status, sim::RunStatus::Complete) << result.message;
  r.summary = result.summary;
  return r;
}

/// The largest |total wheel torque| of a run [N·m].
/// Both wheels' peak torque as the summary reports it; checked against the rows of timeseries.csv
/// (written to fewer digits), so a summary that drifted from the rows fails here on a whole run.
double peakWheelTorque(const Ride& r) {
  const double peak = r.summary["peaks"]["max_abs_total_wheel_torque_Nm"].get<double>();
  const CsvTable t(r.folder + "/timeseries.csv");
  const std::vector<double> left = t.column("wheel_torque_left_Nm"), right = t.column("wheel_torque_right_Nm");
  double fromRows = 0;
  for (std::size_t i = 0; i < left.size(); ++i) fromRows = std::max(fromRows, std::abs(left[i] + right[i]));
  EXPECT_NEAR(peak, fromRows, 1e-6 * peak + 1e-9) << r.folder;
  return peak;
}

/// Scenario A with `tireSet` (of `vehicleFile`, the shipped one if empty) and `more` overrides, named
/// `tag` and the tire set.
Ride scenarioA(const std::string& tireSet, const std::string& vehicleFile = "",
               std::vector<scenario::ScenarioOverride> more = {}, const std::string& tag = "") {
  std::vector<scenario::ScenarioOverride> sets{{"vehicle.tire_set", tireSet}};
  if (!vehicleFile.empty()) sets.push_back({"vehicle.file", vehicleFile});
  sets.insert(sets.end(), more.begin(), more.end());
  return runScenario("scenarios/A-setpoint-still-driver.yaml", sets, "A_" + tag + tireSet);
}

// The rigid-tire answer. The planar vehicle of the run's design (summary.json `planar_model`: body M, J,
// l above the axle; wheels m, J_r, R) with the rotors' spin (J_rotor each, turning N·(phi - theta)
// relative to the chassis), wheels rolling without slip. Lagrange, coordinates theta (pitch) and phi
// (absolute wheel angle), psi = (1 - N)·theta' + N·phi' the rotor's absolute rate:
//   T = ½(2m + M)R²phi'² + J_r·phi'² + M·R·l·cos(theta)·phi'·theta' + ½(M·l² + J)·theta'² + J_rotor·psi²
//   U = M·g·l·cos(theta);  the motor torque C (at the wheels) does work C·(dphi - dtheta), the tires'
//   rolling resistance M_y = f_v·(M + 2m)·g·R·w/sqrt(w² + v0²), w = R·phi' (vehicle/tire_law.h; every
//   tire set has Table II's f_v = 0.01, 2.2 N·m here), -M_y·dphi:
//   a11·theta'' + a12·phi'' - M·g·l·sin(theta) = -C,  a12·theta'' + a22·phi'' - M·R·l·sin(theta)·theta'² = C - M_y
// with a11 = M·l² + J + 2J_rotor(1 - N)², a12 = M·R·l·cos(theta) + 2J_rotor·N(1 - N),
// a22 = (2m + M)R² + 2J_r + 2J_rotor·N². Under C = -G·(z - z_ref), z = [theta, phi, theta', phi'],
// z_ref = [0, x_ref/R, 0, v_ref/R], sampled at 1 kHz and held, integrated by RK4 at 0.1 ms.
struct Planar {
  double M, J, l, m, Jr, R, g, Jrotor, N;
  std::array<double, 4> G;
  double rollingResistance = 0, standstillSpeed = 1;  ///< f_v and the rolling v0 of the run's tire set
};

/// Both tires' rolling resistance on the wheels at wheel angle rate phi' [N·m] (tire_law.cpp's M_y).
double rollingMoment(const Planar& p, double phiRate) {
  const double w = p.R * phiRate;
  return p.rollingResistance * (p.M + 2 * p.m) * p.g * p.R * w / std::sqrt(w * w + p.standstillSpeed * p.standstillSpeed);
}

std::array<double, 4> planarRate(const Planar& p, const std::array<double, 4>& z, double C) {
  const double th = z[0], thd = z[2];
  const double a11 = p.M * p.l * p.l + p.J + 2 * p.Jrotor * (1 - p.N) * (1 - p.N);
  const double a12 = p.M * p.R * p.l * std::cos(th) + 2 * p.Jrotor * p.N * (1 - p.N);
  const double a22 = (2 * p.m + p.M) * p.R * p.R + 2 * p.Jr + 2 * p.Jrotor * p.N * p.N;
  const double b1 = -C + p.M * p.g * p.l * std::sin(th),
               b2 = C - rollingMoment(p, z[3]) + p.M * p.R * p.l * std::sin(th) * thd * thd;
  const double det = a11 * a22 - a12 * a12;
  return {z[2], z[3], (a22 * b1 - a12 * b2) / det, (a11 * b2 - a12 * b1) / det};
}

/// Scenario A's set-point: 1 s at rest, then 1 m/s² up to 1.8 m/s: its speed r, integral I and double
/// integral K at t.
std::array<double, 3> profileA(double t) {
  const double t0 = 1, a = 1, v1 = 1.8, t1 = t0 + v1 / a, x1 = 0.5 * a * (t1 - t0) * (t1 - t0);
  if (t <= t0) return {0, 0, 0};
  if (t <= t1) return {a * (t - t0), 0.5 * a * (t - t0) * (t - t0), a * std::pow(t - t0, 3) / 6};
  const double k1 = a * std::pow(t1 - t0, 3) / 6;
  return {v1, x1 + v1 * (t - t1), k1 + x1 * (t - t1) + 0.5 * v1 * (t - t1) * (t - t1)};
}

/// Scenario A's set-point as the controller follows it: speed and position at t. `window` [s]: the
/// product controller's S-curve (control/profile_s_curve.h), the profile averaged over a centred window,
/// v = (I(t + T/2) - I(t - T/2))/T, x likewise from K; 0: the profile as written.
std::array<double, 2> setpointA(double t, double window = 0) {
  if (window == 0) return {profileA(t)[0], profileA(t)[1]};
  const std::array<double, 3> late = profileA(t + window / 2), early = profileA(t - window / 2);
  return {(late[1] - early[1]) / window, (late[2] - early[2]) / window};
}

/// Scenario A's set-point tracked by the run's sampled state feedback (1 kHz, held between samples) on
/// a model with N states starting at rest: `read(state)` is what the controller reads as
/// [theta, phi, theta', phi'], `rate(state, C)` the state's rate under the torque C at the wheels.
/// RK4 with `substeps` per sample. `positionLeak` [s]: 0, the set-point's own position (the paper's
/// law); else the product law's reference, the set-point speed's integral leaking toward the position
/// read at 1/positionLeak while the set-point moves (control/product_law.h). `window`: setpointA's.
/// `maxSpeedError` [m/s]: 0, the linear law; else the product law's travel part (position and speed
/// terms) held within what that speed error alone asks, the position reference moved with it.
/// Returns the largest |C| [N·m].
template <std::size_t N, class Read, class Rate>
double peakTorqueUnderFeedback(const Planar& p, double duration, int substeps, Read read, Rate rate,
                               double positionLeak = 0, double window = 0, double maxSpeedError = 0) {
  using S = std::array<double, N>;
  S z{};
  const double h = 1e-3 / substeps;
  double peak = 0, position = 0, lastSpeed = 0;
  for (int k = 0; k * 1e-3 < duration; ++k) {
    const auto [v, x] = setpointA(k * 1e-3, window);
    const std::array<double, 4> seen = read(z);
    if (positionLeak > 0) {
      position += 0.5 * (lastSpeed + v) * 1e-3;
      if (v != 0 || lastSpeed != 0) position += (seen[1] * p.R - position) * 1e-3 / positionLeak;
    } else {
      position = x;
    }
    lastSpeed = v;
    const std::array<double, 4> ref = {0, position / p.R, 0, v / p.R};
    double C = 0;
    for (int j = 0; j < 4; ++j) C -= p.G[j] * (seen[j] - ref[j]);
    if (maxSpeedError > 0) {
      const double speedPart = -p.G[3] * (seen[3] - ref[3]), travel = -p.G[1] * (seen[1] - ref[1]) + speedPart;
      const double bound = std::abs(p.G[3]) * maxSpeedError / p.R, held = std::clamp(travel, -bound, bound);
      C += held - travel;
      if (held != travel) position = seen[1] * p.R + (held - speedPart) * p.R / p.G[1];
    }
    peak = std::max(peak, std::abs(C));
    for (int i = 0; i < substeps; ++i) {
      const auto add = [](S a, const S& d, double f) {
        for (std::size_t j = 0; j < N; ++j) a[j] += f * d[j];
        return a;
      };
      const S k1 = rate(z, C), k2 = rate(add(z, k1, h / 2), C), k3 = rate(add(z, k2, h / 2), C),
              k4 = rate(add(z, k3, h), C);
      for (std::size_t j = 0; j < N; ++j) z[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
  }
  return peak;
}

double rigidPeakTorque(const Planar& p, double duration, double positionLeak = 0, double window = 0,
                       double maxSpeedError = 0) {
  return peakTorqueUnderFeedback<4>(
      p, duration, 10, [](const std::array<double, 4>& z) { return z; },
      [&p](const std::array<double, 4>& z, double C) { return planarRate(p, z, C); }, positionLeak, window,
      maxSpeedError);
}

// The same planar vehicle on a tire with a spring: the axle's position x is free of the wheel angle phi
// and the two wheels' contact is the brush's linear range with its relaxation (tire_brush.h),
//   dz/dt = v_s - |x'|·z/sigma,  F = k·z + c·dz/dt  (traction on the vehicle, both wheels),
// slip velocity v_s = R·phi' - x', k = 2·C_kappa/sigma, c = 2·(c/F_z)·F_z. Lagrange in (x, theta, phi):
//   (M + 2m)x'' + M·l·(cos(theta)·theta'' - sin(theta)·theta'²) = F
//   M·l·cos(theta)·x'' + (M·l² + J)·theta'' + 2J_rotor(1 - N)·psi'' - M·g·l·sin(theta) = -C
//   2J_r·phi'' + 2J_rotor·N·psi'' = C - F·R - M_y,   psi'' = (1 - N)·theta'' + N·phi''
// (J_r per wheel, as in planarRate). With a rigid tire (z ≡ 0, x = R·phi) it is planarRate's model.
struct SpringTire {
  double slipStiffnessPerLoad, relaxation, dampingPerLoad;
};

/// What the controller reads as the wheel's angle and speed: the wheel's own (the encoders and the
/// gyro, as the shipped controllers do), or the rolling ones x/R, x'/R (no slip seen).
enum class SpeedSource { WheelSpin, Rolling };

double springTirePeakTorque(const Planar& p, const SpringTire& tire, SpeedSource source, double duration) {
  const double load = 0.5 * (p.M + 2 * p.m) * p.g;  // per wheel
  const double k = 2 * tire.slipStiffnessPerLoad * load / tire.relaxation, c = 2 * tire.dampingPerLoad * load;
  using State7 = std::array<double, 7>;  // x, theta, phi, x', theta', phi', z
  const auto rate = [&](const State7& s, double C) {
    const double ct = std::cos(s[1]), st = std::sin(s[1]);
    const double zd = p.R * s[5] - s[3] - std::abs(s[3]) * s[6] / tire.relaxation, F = k * s[6] + c * zd;
    const double r = 2 * p.Jrotor * (1 - p.N);
    const double A[3][3] = {{p.M + 2 * p.m, p.M * p.l * ct, 0},
                            {p.M * p.l * ct, p.M * p.l * p.l + p.J + r * (1 - p.N), r * p.N},
                            {0, r * p.N, 2 * p.Jr + 2 * p.Jrotor * p.N * p.N}};
    const double b[3] = {F + p.M * p.l * st * s[4] * s[4], -C + p.M * p.g * p.l * st,
                         C - F * p.R - rollingMoment(p, s[5])};
    // Cramer's rule on the 3 × 3 mass matrix.
    const auto det = [](const double m[3][3]) {
      return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
             m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    };
    const double d = det(A);
    double acc[3];
    for (int j = 0; j < 3; ++j) {
      double Aj[3][3];
      for (int r2 = 0; r2 < 3; ++r2)
        for (int c2 = 0; c2 < 3; ++c2) Aj[r2][c2] = c2 == j ? b[r2] : A[r2][c2];
      acc[j] = det(Aj) / d;
    }
    return State7{s[3], s[4], s[5], acc[0], acc[1], acc[2], zd};
  };
  const auto read = [&](const State7& s) {
    return source == SpeedSource::WheelSpin ? std::array<double, 4>{s[1], s[2], s[4], s[5]}
                                            : std::array<double, 4>{s[1], s[0] / p.R, s[4], s[3] / p.R};
  };
  return peakTorqueUnderFeedback<7>(p, duration, 20, read, rate);
}

/// The planar model of a run of the shipped vehicle with its tire set `tireSet`.
Planar planarOf(const nlohmann::json& summary, const std::string& tireSet = "brush") {
  const vehicle::VehicleSpec spec = vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml")).spec;
  const nlohmann::json& p = summary["planar_model"];
  const vehicle::TireSpec& tire = spec.tireSet(tireSet);
  Planar out{p["M_kg"], p["J_kgm2"], p["l_m"], p["m_kg"], p["J_r_kgm2"], p["R_m"], spec.gravity,
             spec.motor.rotorInertia, spec.transmission.totalRatio(), {}, tire.rollingResistance,
             tire.rollingStandstillSpeed};
  for (int j = 0; j < 4; ++j) out.G[static_cast<std::size_t>(j)] = summary["gains"]["used"][j];
  return out;
}

// Under the paper's gains the wheel-speed term (+375 N·m·s/rad here) turns the tire's slip velocity
// into torque: a brush tire rolling at V slips at kappa·V = F_x·V/C_kappa, so its rolling slip damping is
// C_kappa/V, and the peak torque's excess over the rigid tire's falls as C_kappa grows (measured: +41 %
// at the cited C_kappa/F_z = 15, +18 % at 30, +163 % at 7.5; src/vehicle/README.md, "Brush tire"). So the rigid answer is
// the limit of a stiff brush, which this test checks, and the cited tire is ordered between.
TEST(BrushTire, ScenarioAPeakWheelTorqueTendsToTheRigidTiresAsTheSlipStiffnessGrows) {
  if (test::kSanitized) GTEST_SKIP() << "whole runs: Release stage";
  const vehicle::TireSpec& shipped = vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml")).spec.tireSet("brush");
  const double c = shipped.slipStiffnessPerLoad, sigma = shipped.longitudinalRelaxation;
  const std::string file = vehicleWithBrushVariants(
      test::freshFolder("brush_variants"),
      {{"slip-half", c / 2, sigma}, {"slip-double", c * 2, sigma}, {"stiff", 10 * c, sigma},
       {"stiff-slip-half", 5 * c, sigma}, {"stiff-slip-double", 20 * c, sigma},
       {"stiff-relaxation-half", 10 * c, sigma / 2}, {"stiff-relaxation-double", 10 * c, sigma * 2}});
  const Ride brush = scenarioA("brush");
  const double rigid = rigidPeakTorque(planarOf(brush.summary), 10.0);
  const auto peakOf = [&](const std::string& set) {
    const double peak = set == "brush" ? peakWheelTorque(brush) : peakWheelTorque(scenarioA(set, file));
    RecordProperty(set + "_peak_Nm", std::to_string(peak));
    std::printf("scenario A peak wheel torque, %s: %.2f N·m (%+.1f %% of the rigid tire's %.2f N·m)\n", set.c_str(),
                peak, 100 * (peak / rigid - 1), rigid);
    return peak;
  };
  // A stiff brush (10 × the cited slip stiffness) is the rigid tire within 10 %, and so it stays when
  // its slip stiffness or its relaxation length is halved or doubled.
  const double stiff = peakOf("stiff");
  EXPECT_NEAR(stiff, rigid, 0.10 * rigid);
  for (const char* set : {"stiff-slip-half", "stiff-slip-double", "stiff-relaxation-half", "stiff-relaxation-double"})
    EXPECT_NEAR(peakOf(set), stiff, 0.10 * stiff) << set;
  // The cited tire and its halved and doubled slip stiffness: the softer in slip, the larger the peak.
  const double half = peakOf("slip-half"), nominal = peakOf("brush"), twice = peakOf("slip-double");
  EXPECT_GT(half, nominal);
  EXPECT_GT(nominal, twice);
  EXPECT_GT(twice, stiff);
}

// Why the brush's peak exceeds the rigid tire's, in an independent model: the planar vehicle on a tire
// with a spring (springTirePeakTorque) reproduces most of the 3D run's excess when the controller reads
// the wheel's spin, as the shipped controllers do, and none of it when it reads the rolling speed
// x'/R. Rolling at V, a tire of slip stiffness C_kappa resists a slip velocity v_s with C_kappa/V
// (kappa = v_s/V): at frequencies below V/sigma the relaxation length and the contact damping drop out
// of it. The controller's wheel-speed gain (+375 N·m·s/rad, positive feedback) acts on that slip, and
// both wheels' rolling slip damping 2·C_kappa·R²/V is only 388 N·m·s/rad at 1.8 m/s: the slip mode is
// nearly neutral at cruise, and with C_kappa halved it grows. No tire law changes C_kappa/V; reading
// the speed from the ground removes the term, and then the tire's parameters do not matter.
TEST(BrushTire, ThePeakTorquesExcessIsTheWheelSpeedFeedbackOfTheTiresSlip) {
  if (test::kSanitized) GTEST_SKIP() << "a whole run: Release stage";
  const vehicle::TireSpec& shipped = vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml")).spec.tireSet("brush");
  const Ride brush = scenarioA("brush");
  const Planar p = planarOf(brush.summary);
  const double duration = 5, rigid = rigidPeakTorque(p, duration), measured = peakWheelTorque(brush);
  const SpringTire cited{shipped.slipStiffnessPerLoad, shipped.longitudinalRelaxation, shipped.contactDampingPerLoad};
  const double load = 0.5 * (p.M + 2 * p.m) * p.g;
  std::printf("rolling slip damping at 1.8 m/s, both wheels: %.0f N·m·s/rad; the wheel-speed gain: %.0f\n",
              2 * cited.slipStiffnessPerLoad * load * p.R * p.R / 1.8, -p.G[3]);
  const double wheel = springTirePeakTorque(p, cited, SpeedSource::WheelSpin, duration);
  std::printf("planar, spring tire, wheel speed fed back: %.1f N·m; 3D run %.1f; rigid %.1f\n", wheel, measured, rigid);
  EXPECT_GT(wheel, 1.2 * rigid);
  EXPECT_GT(wheel - rigid, 0.5 * (measured - rigid));  // most of the 3D run's excess
  const double softer = springTirePeakTorque(
      p, {cited.slipStiffnessPerLoad / 2, cited.relaxation, cited.dampingPerLoad}, SpeedSource::WheelSpin, duration);
  std::printf("planar, spring tire with C_kappa halved, wheel speed fed back: %.1f N·m\n", softer);
  EXPECT_GT(softer, wheel);
  for (const auto& [name, tire] : std::vector<std::pair<std::string, SpringTire>>{
           {"cited", cited},
           {"C_kappa / 2", {cited.slipStiffnessPerLoad / 2, cited.relaxation, cited.dampingPerLoad}},
           {"C_kappa x 2", {cited.slipStiffnessPerLoad * 2, cited.relaxation, cited.dampingPerLoad}},
           {"sigma / 2", {cited.slipStiffnessPerLoad, cited.relaxation / 2, cited.dampingPerLoad}},
           {"sigma x 2", {cited.slipStiffnessPerLoad, cited.relaxation * 2, cited.dampingPerLoad}}}) {
    const double rolling = springTirePeakTorque(p, tire, SpeedSource::Rolling, duration);
    std::printf("planar, spring tire %s, rolling speed fed back: %.2f N·m (%+.2f %%)\n", name.c_str(), rolling,
                100 * (rolling / rigid - 1));
    EXPECT_NEAR(rolling, rigid, 0.02 * rigid) << name;
  }
}

/// Prints and records a product-controller run's peak wheel torque against the rigid tire's.
double reportProductPeak(const std::string& set, double peak, double rigid) {
  ::testing::Test::RecordProperty(set + "_peak_Nm", std::to_string(peak));
  std::printf("scenario A, peak wheel torque, %s: %.2f N·m (%+.1f %% of the rigid tire's %.2f N·m)\n", set.c_str(),
              peak, 100 * (peak / rigid - 1), rigid);
  return peak;
}

/// Scenario A under the product controller with `product` overrides, on the shipped brush and on it
/// with its slip stiffness or longitudinal relaxation length halved or doubled, each alone, against the
/// rigid tire under the same law (its position reference leaking as the product's does, the set-point
/// as it follows it: `window`, setpointA's). Expects each peak within 10 % of the rigid tire's and of
/// the shipped brush's. Lateral relaxation does not enter: A drives straight.
struct ProductPeaks {
  double rigid, nominal;
  std::string variants;  ///< the vehicle file with the variants' tire sets
};

ProductPeaks productPeaksAgainstTheRigidTire(const std::vector<scenario::ScenarioOverride>& product, double window,
                                             const std::string& tag, double maxSpeedError) {
  const vehicle::TireSpec& shipped = vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml")).spec.tireSet("brush");
  const double c = shipped.slipStiffnessPerLoad, sigma = shipped.longitudinalRelaxation;
  ProductPeaks out;
  out.variants = vehicleWithBrushVariants(test::freshFolder("brush_" + tag + "variants"),
                                          {{"slip-half", c / 2, sigma}, {"slip-double", c * 2, sigma},
                                           {"relaxation-half", c, sigma / 2}, {"relaxation-double", c, sigma * 2}});
  const Ride nominalRun = scenarioA("brush", "", product, tag);
  out.rigid = rigidPeakTorque(planarOf(nominalRun.summary), 10.0, control::ProductControllerSettings{}.positionLeak,
                              window, maxSpeedError);
  out.nominal = reportProductPeak(tag + "brush", peakWheelTorque(nominalRun), out.rigid);
  EXPECT_NEAR(out.nominal, out.rigid, 0.10 * out.rigid);
  for (const char* set : {"slip-half", "slip-double", "relaxation-half", "relaxation-double"}) {
    const double peak = reportProductPeak(tag + set, peakWheelTorque(scenarioA(set, out.variants, product, tag)), out.rigid);
    EXPECT_NEAR(peak, out.rigid, 0.10 * out.rigid) << tag << set;
    EXPECT_NEAR(peak, out.nominal, 0.10 * out.nominal) << tag << set;
  }
  return out;
}

// The same under the product controller, whose ground-speed estimate reads each wheel less the slip
// its tyre needs for the motor's force (control/ground_speed_estimator.h): the controller's speed
// feedback no longer acts on the tyre's slip, so the peak is the rigid tyre's (the planar model under
// the product law: its position reference leaks toward the position read) within 10 %, and it moves by
// less than 10 % when the tyre's slip stiffness or relaxation length is halved or doubled while the
// controller keeps its model of the cited tyre. Without the model (tyre_slip_stiffness_per_load = 0)
// the estimate follows the wheels' creep and the peak is the paper's law's excess again.
// Here on the profile as written (profile_jerk_m_per_s3 = 0), the larger peak (70 N·m at the ramp's end),
// under the linear law (max_speed_error_m_per_s = 0): the ramp's corners as written saturate the travel
// part, and saturated the halved slip stiffness's peak is 14.7 % above the rigid tire's (75.96 against
// 66.24 N·m, measured); the shipped S-curve, next, stays within 3.1 % saturated.
TEST(BrushTire, UnderTheProductControllerScenarioAPeakWheelTorqueIsTheRigidTiresWhateverItsSlipStiffnessOrRelaxation) {
  if (test::kSanitized) GTEST_SKIP() << "whole runs: Release stage";
  // The controller calibrated for the shipped brush (C_kappa/F_z = 15, bodies/vehicle.yaml).
  std::vector<scenario::ScenarioOverride> product{{"controller.mode", "product"},
                                                 {"controller.product.tyre_slip_stiffness_per_load", "15"},
                                                 {"controller.product.profile_jerk_m_per_s3", "0"},
                                                 {"controller.product.max_speed_error_m_per_s", "0"}};
  const ProductPeaks peaks = productPeaksAgainstTheRigidTire(product, 0, "product_", 0);
  product.push_back({"controller.product.tyre_slip_stiffness_per_load", "0"});
  EXPECT_GT(reportProductPeak("product_brush, no slip model",
                              peakWheelTorque(scenarioA("brush", "", product, "product_no_model_")), peaks.rigid),
            1.2 * peaks.rigid);
}

// As shipped, the product controller follows A's profile through its S-curve (profile_jerk_m_per_s3,
// 3 m/s³: the 1 m/s² ramp's corners spread over T = 1/3 s), which halves the peak (40 N·m), and its
// travel part saturated (max_speed_error_m_per_s, 0.5 m/s); the rigid tire follows the same S-curve
// (setpointA's window) under the same saturated law, so like is compared with like. Calibrated for
// the brush (15) the criteria hold (within 3.1 %, measured); with the controller's default (0, no
// tyre model, the paper's law tyre's setting) the brush's softer half reads its creep as speed and
// peaks higher (6.0 % over the rigid tire's, measured; 14 % with the linear law, src/vehicle/README.md,
// "Brush tire").
TEST(BrushTire, UnderTheShippedProductControllerOnItsSCurveScenarioAPeakWheelTorqueIsTheRigidTires) {
  if (test::kSanitized) GTEST_SKIP() << "whole runs: Release stage";
  const double window = 1.0 / control::ProductControllerSettings{}.profileJerk;  // A's corners: 1 m/s² each
  std::vector<scenario::ScenarioOverride> product{{"controller.mode", "product"},
                                                 {"controller.product.tyre_slip_stiffness_per_load", "15"}};
  const ProductPeaks peaks =
      productPeaksAgainstTheRigidTire(product, window, "product_s_curve_", control::ProductControllerSettings{}.maxSpeedError);
  product.push_back({"controller.product.tyre_slip_stiffness_per_load", "0"});
  const double noModel = reportProductPeak("product_s_curve_slip-half, no slip model",
                                           peakWheelTorque(scenarioA("slip-half", peaks.variants, product, "product_s_no_model_")),
                                           peaks.rigid);
  EXPECT_GT(noModel, 1.03 * peaks.rigid);
  EXPECT_GT(noModel, peaks.nominal);
}

/// Scenario A's vehicle (rigid driver) driven 5 m up a 10 % grade and stopped there; the controller
/// then holds its position reference. Returns how far the vehicle moves from 15 s to 25 s [m].
double creepOnTheGrade(const std::string& tireSet, const std::string& mode = "paper",
                       std::vector<scenario::ScenarioOverride> more = {}) {
  std::vector<scenario::ScenarioOverride> sets{
      {"vehicle.tire_set", tireSet},
      {"controller.mode", mode},
      {"ground", std::string(RIDERSIM_TEST_DATA) + "/grounds/grade-up-10pct.yaml"},
      {"safety.enabled", "false"},
      {"duration_s", "25"},
      {"setpoint.speed", "[{hold: {duration_s: 0.5}}, {ramp: {to_m_per_s: 0.8, rate_m_per_s2: 0.5}},"
                         " {hold: {duration_s: 6}}, {ramp: {to_m_per_s: 0, rate_m_per_s2: 0.5}}]"}};
  sets.insert(sets.end(), more.begin(), more.end());
  const Ride r = runScenario("scenarios/A-setpoint-still-driver.yaml", sets, "grade_" + mode + "_" + tireSet);
  const CsvTable t(r.folder + "/timeseries.csv");
  const std::vector<double> time = t.column("time_s"), x = t.column("x_m");
  double x15 = 0, x25 = 0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] <= 15.0) x15 = x[i];
    x25 = x[i];
  }
  EXPECT_GT(x15, 4.5);  // parked on the grade, past its vertical curve (3.5 m)
  return x25 - x15;
}

TEST(BrushTire, ParkedOnATenPercentGradeTheVehicleDoesNotCreepButOnThePapersLawItDoes) {
  if (test::kSanitized) GTEST_SKIP() << "whole runs: Release stage";
  const double brush = creepOnTheGrade("brush"), paper = creepOnTheGrade("rubber");
  RecordProperty("brush_creep_mm", std::to_string(1000 * brush));
  RecordProperty("paper_law_creep_mm", std::to_string(1000 * paper));
  std::printf("creep on a 10 %% grade in 10 s: brush %.3g mm, paper's law (rubber) %.2f mm\n", 1000 * brush,
              1000 * paper);
  EXPECT_LT(std::abs(brush), 1e-3);
  EXPECT_GT(std::abs(paper), 10e-3);  // the velocity-regularised law slips under the grade's pull
}

// The product controller holds the parked vehicle on the brush too, calibrated for it (15, as the
// type-approval scenarios run it): at rest the slip model reads no slip (it scales with the speed),
// and the brush is a spring. On the paper's law's tyre (`rubber`) the same controller creeps as the
// paper's law does: the hold is the tyre's, not the controller's.
TEST(BrushTire, ParkedOnATenPercentGradeUnderTheProductControllerTheVehicleDoesNotCreep) {
  if (test::kSanitized) GTEST_SKIP() << "whole runs: Release stage";
  const double creep = creepOnTheGrade("brush", "product", {{"controller.product.tyre_slip_stiffness_per_load", "15"}});
  const double rubber = creepOnTheGrade("rubber", "product");
  RecordProperty("product_brush_creep_mm", std::to_string(1000 * creep));
  RecordProperty("product_rubber_creep_mm", std::to_string(1000 * rubber));
  std::printf("creep on a 10 %% grade in 10 s, product controller: brush %.3g mm, rubber %.2f mm\n", 1000 * creep,
              1000 * rubber);
  EXPECT_LT(std::abs(creep), 1e-3);
  EXPECT_GT(std::abs(rubber), 10e-3);
}

}  // namespace
}  // namespace ridersim

// The 3D model under the paper's sampled state feedback: against an independent planar integration,
// and with the two tire sets (the printed one spins the wheels up, the default one balances).

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "paper_feedback.h"
#include "rig_test_support.h"

namespace ridersim {
namespace {

using testing::accurate;
using testing::advance;
using testing::PaperFeedback;
using testing::SpeedRamp;

struct Trace {
  std::vector<double> time, pitch, speed;
};

// The nonlinear planar 2-DOF model, derived here from Lagrange's equations (not the paper's eq. 11).
// Coordinates: theta (pitch, forward positive) and phi (absolute wheel angle, forward positive); the
// wheels roll without slip, axle at x = R·phi; the body (mass M, inertia J about its COM) has its COM
// at (x + l·sin theta, l·cos theta) above the axle; two wheels of mass m and spin inertia J_r.
//   T = ½(2m + M)R²phi'² + J_r·phi'² + M·R·l·cos(theta)·phi'·theta' + ½(M·l² + J)·theta'²
//   U = M·g·l·cos(theta)
// and the motor torque C does virtual work C·(dphi - dtheta). Lagrange gives
//   (M·l² + J)·theta'' + M·R·l·cos(theta)·phi'' - M·g·l·sin(theta)                 = -C
//   M·R·l·cos(theta)·theta'' + ((2m + M)R² + 2J_r)·phi'' - M·R·l·sin(theta)·theta'² = +C
struct PlanarBody {
  double M, J, l, m, Jr, R, g;
};

std::array<double, 4> planarDerivative(const PlanarBody& p, const std::array<double, 4>& z, double c) {
  const double th = z[0], thd = z[2];
  const double a11 = p.M * p.l * p.l + p.J, a12 = p.M * p.R * p.l * std::cos(th);
  const double a22 = (2 * p.m + p.M) * p.R * p.R + 2 * p.Jr;
  const double b1 = -c + p.M * p.g * p.l * std::sin(th);
  const double b2 = c + p.M * p.R * p.l * std::sin(th) * thd * thd;
  const double det = a11 * a22 - a12 * a12;
  return {z[2], z[3], (a22 * b1 - a12 * b2) / det, (a11 * b2 - a12 * b1) / det};
}

/// Classical RK4 with 10 substeps per 1 ms controller sample, torque held between samples.
Trace integratePlanar(const PlanarBody& p, const SpeedRamp& setpoint, double duration, double sample) {
  Trace out;
  std::array<double, 4> z = {0, 0, 0, 0};
  const int samples = static_cast<int>(std::lround(duration / 1e-3)), substeps = 10;
  const int every = static_cast<int>(std::lround(sample / 1e-3));
  const double h = 1e-3 / substeps;
  for (int k = 0; k <= samples; ++k) {
    const double t = k * 1e-3;
    if (k % every == 0) {
      out.time.push_back(t);
      out.pitch.push_back(z[0]);
      out.speed.push_back(p.R * z[3]);
    }
    const double c = testing::paperTorque(z, testing::referenceState(setpoint, p.R, t));
    for (int i = 0; i < substeps; ++i) {
      const auto add = [](std::array<double, 4> a, const std::array<double, 4>& d, double f) {
        for (int j = 0; j < 4; ++j) a[j] += f * d[j];
        return a;
      };
      const auto k1 = planarDerivative(p, z, c), k2 = planarDerivative(p, add(z, k1, h / 2), c);
      const auto k3 = planarDerivative(p, add(z, k2, h / 2), c), k4 = planarDerivative(p, add(z, k3, h), c);
      for (int j = 0; j < 4; ++j) z[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
  }
  return out;
}

double peak(const std::vector<double>& x) {
  double m = 0;
  for (double v : x) m = std::max(m, std::abs(v));
  return m;
}

TEST(ClosedLoop, ReducedModelFollowsTheIndependentPlanarIntegration) {
  const vehicle::VehicleSpec spec = testing::shippedVehicle();
  // Stiff, slip-free tires: Table II's springs 100 times stiffer (deflection 0.03 mm, so the rolling
  // radius is R), damped, no rolling resistance (the planar model has none); no rotor inertia.
  // "Slip-free" is approached with a friction coefficient of 5 (slip speed ∝ v_mus/mu): the largest
  // difference to the planar traces falls as 1/mu (measured 5.5 %, 2.8 %, 1.9 %, 1.2 % of the pitch peak
  // for mu = 0.95, 2, 3, 5), i.e. it is the tire's slip, not a modelling difference. A smaller v_mus
  // does the same but makes the slip law stiffer still (time constant J_wheel/b_slip ∝ v_mus/mu).
  vehicle::TireSpec tire = spec.defaultTire();
  tire.verticalStiffness *= 100;
  tire.verticalDamping *= 10;
  tire.muStatic = tire.muDynamic = 5;
  model::RigOptions options;
  options.vehicle.tireOverride = tire;
  options.vehicle.tireSwitches.rollingResistance = false;
  options.vehicle.rotorBodies = false;
  model::Rig rig(spec, options);
  const vehicle::VehicleModel& v = rig.vehicle();
  const SpeedRamp setpoint = testing::rampSetpoint(1.0, 1.0, 1.8);
  const double duration = 5.0, sample = 0.01;
  auto* feedback = new PaperFeedback(v, setpoint, 1e-3);
  rig.system().addEventHandler(feedback);
  SimTK::State s = rig.restingState();
  feedback->apply(s);
  Trace model;
  advance(rig.system(), s, duration, accurate(1e-6), sample, [&](const SimTK::State& x) {
    model.time.push_back(x.getTime());
    model.pitch.push_back(v.sensors().imu(x).pitch);
    model.speed.push_back(v.chassis().getBodyOriginVelocity(x)[0]);
  });

  const PlanarBody body{spec.lumped.mass, spec.lumped.inertia, spec.lumped.comAboveAxle, spec.wheel.mass,
                        spec.wheel.spinInertia, spec.wheel.radius, spec.gravity};
  const Trace planar = integratePlanar(body, setpoint, duration, sample);
  ASSERT_EQ(model.time.size(), planar.time.size());
  const double pitchPeak = peak(planar.pitch), speedPeak = peak(planar.speed);
  double pitchError = 0, speedError = 0;
  for (std::size_t k = 0; k < planar.time.size(); ++k) {
    pitchError = std::max(pitchError, std::abs(model.pitch[k] - planar.pitch[k]));
    speedError = std::max(speedError, std::abs(model.speed[k] - planar.speed[k]));
  }
  RecordProperty("pitch_peak_deg", std::to_string(pitchPeak * 180 / M_PI));
  RecordProperty("pitch_error_of_peak", std::to_string(pitchError / pitchPeak));
  RecordProperty("speed_error_of_peak", std::to_string(speedError / speedPeak));
  EXPECT_NEAR(planar.speed.back(), 1.8, 0.01);  // the set-point is reached
  EXPECT_LT(pitchError, 0.02 * pitchPeak);
  EXPECT_LT(speedError, 0.02 * speedPeak);
}

/// Runs the full vehicle (rotors, lumped driver) with tire set `tireSet` under the paper's feedback from
/// 0.5° of forward pitch at rest, and returns the largest slip speed seen and whether a motor saturated.
struct BalanceRun {
  double largestSlip = 0, finalPitch = 0, finalSlip = 0;
  bool saturated = false;
};

BalanceRun balanceFromLean(const std::string& tireSet, double duration,
                           const model::IntegratorSettings& integrator = accurate(1e-5)) {
  model::RigOptions options;
  options.vehicle.tireSet = tireSet;
  model::Rig rig(testing::shippedVehicle(), options);
  const vehicle::VehicleModel& v = rig.vehicle();
  auto* feedback = new PaperFeedback(v, SpeedRamp{}, 1e-3);
  rig.system().addEventHandler(feedback);
  SimTK::State s = rig.restingState();
  // 0.5° asks the wheels for C = 6423·0.0087 = 56 N·m, well within the traction mu_s·m·g·R = 195 N·m
  // (2° would ask 224 N·m and slip any tire into its falling branch).
  v.chassis().setQToFitRotation(s, SimTK::Rotation(-0.5 * SimTK::Pi / 180, SimTK::ZAxis));
  feedback->apply(s);
  BalanceRun run;
  advance(rig.system(), s, duration, integrator, 0.01, [&](const SimTK::State& x) {
    for (Side side : kBothSides) {
      run.largestSlip = std::max(run.largestSlip, std::abs(v.tire(side).contact(x).slipSpeed));
      run.saturated = run.saturated || v.motors().output(x, side).saturated();
    }
    run.finalPitch = v.sensors().imu(x).pitch;
    run.finalSlip = std::abs(v.tire(Side::Left).contact(x).slipSpeed);
  });
  return run;
}

TEST(ClosedLoop, PrintedTireSetSpinsTheWheelsUpUnderThePapersGains) {
  // Slip damping 2·1.5·mu_s·F_z·R²/v_mus ≈ 21 N·m·s/rad, far below the wheel-speed gain 409.
  const BalanceRun run = balanceFromLean("paper-table-II", 0.3);
  EXPECT_GT(run.largestSlip, 2.0);  // m/s: the wheels spin on the ground
  EXPECT_TRUE(run.saturated);       // and the motors are driven to their limits, reported
}

TEST(ClosedLoop, DefaultTireSetBalancesUnderThePapersGains) {
  // Slip damping ≈ 640 N·m·s/rad > 409: the wheel-spin mode is damped.
  const BalanceRun run = balanceFromLean("rubber-adams", 3.0);
  EXPECT_LT(run.largestSlip, 0.05);
  EXPECT_FALSE(run.saturated);
  EXPECT_LT(std::abs(run.finalPitch), 0.1 * SimTK::Pi / 180);
  EXPECT_LT(run.finalSlip, 1e-3);
}

TEST(ClosedLoop, DefaultIntegratorHandlesTheStiffSlipModeWhereRK2At1msCannot) {
  // The wheel-spin mode decays at b_slip/J_wheels ≈ 643/0.279 ≈ 2300 1/s: h·lambda = 2.3 at 1 ms is
  // outside RK2's stability interval (2) and inside the adaptive RKM's error control.
  const BalanceRun byDefault = balanceFromLean("rubber-adams", 1.0, model::IntegratorSettings{});
  EXPECT_LT(byDefault.largestSlip, 0.05);
  EXPECT_LT(std::abs(byDefault.finalPitch), 0.5 * SimTK::Pi / 180);
  model::IntegratorSettings rk2;
  rk2.kind = model::IntegratorKind::RungeKutta2;
  rk2.fixedStep = 1e-3;
  const BalanceRun unstable = balanceFromLean("rubber-adams", 1.0, rk2);
  EXPECT_GT(unstable.largestSlip, 1.0);
}

}  // namespace
}  // namespace ridersim

// The riderless stop (control/riderless_stop.h) on the shipped vehicle alone, against hand figures and
// against the planar model's nonlinear equations integrated here: the planned torque alone, without
// feedback, must bring the vehicle from 1 m/s to rest with its chassis upright.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "control/riderless_stop.h"
#include "core/units.h"

namespace ridersim {
namespace {

using units::kDegree;

// The vehicle alone as the simulated run lumps it (summary.json gains.riderless.planar_model: 22 kg,
// 0.0261 kg·m² about its centre of mass 8.49 cm below the axle), each wheel 3 kg with 0.07 kg·m² and
// its rotor through the 11.8 gear (5e-4·11.8² kg·m²), the rotors coupling chassis and wheels
// (model::RotorLumping::Coupled).
control::PlanarParameters vehicleAlone() {
  return {22, 0.0261126, -0.0848636, 3, 0.07 + 5e-4 * 11.8 * 11.8, 0.22, 9.81, 5e-4, 11.8};
}

const double kForward = 27 * kDegree, kBackward = 17 * kDegree, kRamp = 0.15;
// The shape as each test names it (returnFraction 0: back upright in one step).
control::RiderlessStop::Shape shape(double returnFraction = 0) { return {kForward, kBackward, kRamp, returnFraction}; }

/// The planar model's nonlinear equations under the torque C: returns theta'', phi''. Written out here
/// from the kinetic energy, each rotor spinning at theta' + N (phi' - theta') with J_m (of which J_m
/// is already in the body's J, the rotor pitching with the chassis, and N² J_m in the wheel's J_r):
///   M11 = M l² + J + 2 J_m ((1 - N)² - 1),  M12 = M R l cos th + 2 J_m N (1 - N).
std::array<double, 2> accelerations(const control::PlanarParameters& p, double th, double thd, double C) {
  const double Jm = p.rotorSpinInertia, N = p.gearRatio;
  const double M11 = p.bodyMass * p.comHeight * p.comHeight + p.bodyInertia + 2 * Jm * ((1 - N) * (1 - N) - 1);
  const double M12 = p.bodyMass * p.wheelRadius * p.comHeight;
  const double M22 = 2 * p.wheelMass * p.wheelRadius * p.wheelRadius + 2 * p.wheelInertia +
                     p.bodyMass * p.wheelRadius * p.wheelRadius;
  const double a = M11, b = M12 * std::cos(th) + 2 * Jm * N * (1 - N), d = M22;
  const double r1 = p.bodyMass * p.gravity * p.comHeight * std::sin(th) - C, r2 = C + M12 * std::sin(th) * thd * thd;
  const double det = a * d - b * b;
  return {(d * r1 - b * r2) / det, (a * r2 - b * r1) / det};
}

// Hand figures: holding theta, the wheels decelerate at R·M g l sin(theta) / (M12(theta) + M22)
// = 0.22·(-18.32·0.454)/(-0.411·0.891 - 0.127 + 1.634) = 1.60 m/s² at 27° (1.44 without the rotors'
// coupling, M12 = -0.411 alone); each half-cosine ramp of 0.15 s loses about a·ramp/2 of speed, so the
// hold from 1 m/s is about (1 - 1.60·0.15)/1.60 = 0.48 s and the stop about 0.78 s.
TEST(RiderlessStop, From1mpsTheChassisTiltsTo27DegreesAndTheStopTakes078s) {
  const control::RiderlessStop stop(vehicleAlone(), shape());
  const control::RiderlessStop::Plan plan = stop.plan(1.0);
  EXPECT_DOUBLE_EQ(plan.pitch, kForward);
  EXPECT_NEAR(plan.hold, 0.48, 0.01);
  EXPECT_NEAR(plan.duration, plan.hold + 2 * kRamp, 1e-12);
  const control::RiderlessStop::Point held = stop.at(plan, kRamp + 0.5 * plan.hold);
  EXPECT_NEAR(held.acceleration, -1.60, 0.01);
  EXPECT_DOUBLE_EQ(held.pitch, kForward);
  // The plan ends at rest, upright and still, and is continuous there.
  const control::RiderlessStop::Point end = stop.at(plan, plan.duration - 1e-6);
  EXPECT_NEAR(end.speed, 0, 1e-5);
  EXPECT_NEAR(end.pitch, 0, 1e-6);
  EXPECT_NEAR(end.pitchRate, 0, 1e-3);
  const control::RiderlessStop::Point after = stop.at(plan, plan.duration + 0.1);
  EXPECT_EQ(after.speed, 0);
  EXPECT_EQ(after.torque, 0);
}

// The plan is the planar model's own motion: its torque, applied alone from the plan's start state,
// drives the model through the planned pitch to rest, with the return in one step or in two.
// (Semi-implicit Euler at 20 µs.) Coming back upright rolls the vehicle back (riderless_stop.h): after
// its speed first falls below 5 cm/s, it moves 1.7 cm from 1 m/s in one step, 0.7 cm in two.
TEST(RiderlessStop, ThePlannedTorqueAloneBringsThePlanarModelToRestUpright) {
  const control::PlanarParameters p = vehicleAlone();
  for (double fraction : {0.0, 0.5}) {
    const control::RiderlessStop stop(p, shape(fraction));
    for (double v0 : {1.0, 0.5, -0.6}) {
      const control::RiderlessStop::Plan plan = stop.plan(v0);
      double th = 0, thd = 0, phid = v0 / p.wheelRadius, peak = 0, worst = 0, x = 0, rest = NAN, moved = 0;
      const double h = 2e-5;
      for (double t = 0; t < plan.duration; t += h) {
        const control::RiderlessStop::Point planned = stop.at(plan, t);
        worst = std::max(worst, std::abs(th - planned.pitch));
        const std::array<double, 2> acc = accelerations(p, th, thd, planned.torque);
        thd += h * acc[0];
        phid += h * acc[1];
        th += h * thd;
        x += h * p.wheelRadius * phid;
        if (std::isnan(rest) && std::abs(p.wheelRadius * phid) < 0.05) rest = x;
        if (!std::isnan(rest)) moved = std::max(moved, std::abs(x - rest));
        peak = std::max(peak, std::abs(th));
      }
      EXPECT_NEAR(phid * p.wheelRadius, 0, 2e-3) << v0 << " " << fraction;        // at rest
      EXPECT_NEAR(th, 0, 0.05 * kDegree) << v0 << " " << fraction;                // upright
      EXPECT_NEAR(thd, 0, 0.5 * kDegree) << v0 << " " << fraction;                // and still
      EXPECT_LT(worst, 0.05 * kDegree) << v0 << " " << fraction;                  // on the planned pitch throughout
      EXPECT_LE(peak, (v0 > 0 ? kForward : kBackward) + 0.05 * kDegree) << v0 << " " << fraction;
      if (v0 == 1.0) {
        RecordProperty(fraction > 0 ? "moved_after_first_rest_two_steps_m" : "moved_after_first_rest_one_step_m",
                       std::to_string(moved));
        if (fraction > 0) EXPECT_LT(moved, 0.008);
        else EXPECT_GT(moved, 0.014);
      }
    }
  }
}

// Reversing, the chassis tilts back, by the backward pitch; too slow for two full ramps, it tilts less
// and takes the two ramps only; from rest there is nothing to plan.
TEST(RiderlessStop, ReversingTiltsBackSlowTiltsLessAtRestNothing) {
  const control::RiderlessStop stop(vehicleAlone(), shape());
  const control::RiderlessStop::Plan back = stop.plan(-1.0);
  EXPECT_DOUBLE_EQ(back.pitch, -kBackward);
  EXPECT_GT(back.hold, stop.plan(1.0).hold);  // less tilt, less deceleration
  const control::RiderlessStop::Plan slow = stop.plan(0.1);
  EXPECT_EQ(slow.hold, 0);
  EXPECT_NEAR(slow.duration, 2 * kRamp, 1e-12);
  EXPECT_GT(slow.pitch, 0);
  EXPECT_LT(slow.pitch, kForward);
  EXPECT_NEAR(stop.at(slow, slow.duration - 1e-6).speed, 0, 1e-5);
  EXPECT_EQ(stop.plan(0).duration, 0);
}

// Unpowered (C = 0) the wheels' row keeps M12(th)·th' + M22·phi': the vehicle rolls on at
// v + R·M12·th'/M22 on average over its chassis' swing. Hand figure: at 4 cm/s, upright, pitching at
// 0.2 rad/s, 0.04 + 0.22·(-0.538)·0.2/1.634 = 0.0255 m/s. Integrated on the planar model with no torque
// from that state, the axle's mean speed over the next 2 s (about four swings) is that.
TEST(RiderlessStop, TheUnpoweredSpeedIsWhatTheFreeVehicleRollsOnAt) {
  const control::PlanarParameters p = vehicleAlone();
  const control::RiderlessStop stop(p, shape(0.5));
  const double v = 0.04, thd0 = 0.2;
  EXPECT_NEAR(stop.unpoweredSpeed(v, 0, thd0), 0.0255, 2e-4);
  EXPECT_EQ(stop.unpoweredSpeed(v, 0.3, 0), v);
  double th = 0, thd = thd0, phid = v / p.wheelRadius, x = 0;
  const double h = 2e-5, span = 2.0;
  for (double t = 0; t < span; t += h) {
    const std::array<double, 2> acc = accelerations(p, th, thd, 0);
    thd += h * acc[0];
    phid += h * acc[1];
    th += h * thd;
    x += h * p.wheelRadius * phid;
  }
  // What is left over is the swing's own excursion, R·M12·(th - th0)/M22 (about 1 mm for this 1° swing).
  EXPECT_NEAR(x / span, stop.unpoweredSpeed(v, 0, thd0), 1e-3);
}

}  // namespace
}  // namespace ridersim

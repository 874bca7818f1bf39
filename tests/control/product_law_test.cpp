// The product controller (control/product_law.h) and its parts, on fixed readings and on the loaded
// planar model (control/loaded_planar_model.h), against hand calculations.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "control/balance_controller.h"
#include "control/controller_design.h"
#include "control/ground_speed_estimator.h"
#include "control/jerk_limited_reference.h"
#include "control/loaded_planar_model.h"
#include "control/traction_control.h"
#include "core/side.h"

namespace ridersim {
namespace {

// Table IV (the paper's lumped vehicle and driver); the plant's wheel adds the rotor seen through the
// 11.8 gear (5e-4·11.8² = 0.0696 kg·m²), as the simulated vehicle has it.
control::PlanarParameters tableIV() { return {89, 30.19, 0.71, 3, 0.07, 0.22, 9.81}; }
control::PlanarParameters plantIV() {
  control::PlanarParameters p = tableIV();
  p.wheelInertia += 5e-4 * 11.8 * 11.8;
  return p;
}
// Both tyres' slip damping at the static load: 1.5·mu_s/v_mus·F_z (vehicle/tire_law.h) for the
// shipped rubber tyre (mu_s 0.95, v_mus 0.13 m/s) under (89 + 6) kg.
const double kSlipDamping = 1.5 * 0.95 / 0.13 * (89 + 6) * 9.81;

Eigen::RowVector4d paperGains() { return control::designController(tableIV(), control::paperPoles()).gains; }

// Rolling without slip (c0 -> infinity) at full load, the product law on an ideal estimate is the
// paper's law: its loop has the paper's design poles (plus the fast slip modes).
TEST(LoadedPlanarModel, ProductLawOnRigidRollingHasThePapersPoles) {
  const control::ProductLinearLaw law{paperGains(), 20, 0};
  const Eigen::MatrixXd A = control::productLoopOnLoad(tableIV(), {1.0, 1e9}, law);
  const Eigen::VectorXcd eig = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
  for (const control::Pole& pole : control::paperPoles()) {
    double nearest = 1e9;
    for (int k = 0; k < eig.size(); ++k) nearest = std::min(nearest, std::abs(eig(k) - pole));
    EXPECT_LT(nearest, 0.05) << pole;
  }
}

// The finding: the paper's loop is stable on a loaded wheel only. On the shipped tyre it loses
// stability between 70 % and 60 % of the static load; the product law stays stable down to 5 %, and in
// free flight (no load) has no growing mode.
TEST(LoadedPlanarModel, PaperLoopTurnsUnstableWhenUnloadedProductLoopDoesNot) {
  const Eigen::RowVector4d G = paperGains();
  EXPECT_LT(control::largestRealPart(control::paperLoopOnLoad(plantIV(), {0.7, kSlipDamping}, G)), 0);
  EXPECT_GT(control::largestRealPart(control::paperLoopOnLoad(plantIV(), {0.6, kSlipDamping}, G)), 50);
  EXPECT_GT(control::largestRealPart(control::paperLoopOnLoad(plantIV(), {0.0, kSlipDamping}, G)), 1000);
  const control::ProductLinearLaw law{G, 20, 0};
  for (double load : {1.0, 0.8, 0.6, 0.4, 0.2, 0.1, 0.05})
    EXPECT_LT(control::largestRealPart(control::productLoopOnLoad(plantIV(), {load, kSlipDamping}, law)), -0.05)
        << load;
  EXPECT_LT(control::largestRealPart(control::productLoopOnLoad(plantIV(), {0.0, kSlipDamping}, law)), 1e-6);
}

// The table in src/control/README.md: the largest real part of the closed loop's eigenvalues [1/s] and its least
// damping ratio against the wheel load, for the paper's law, the product law on an ideal estimate, and
// on the complementary filter (w_c = 3/s) with the wheels fully trusted (no trust gate), and the
// product law with its position reference leaking toward the estimate (tau = 1 s, the default). Asserts
// that the product law's margin is never worse than the paper's, and that the leak keeps the loop
// stable on any load (it is slower than the balance: its pole moves the position mode, not the balance).
TEST(LoadedPlanarModel, MarginAgainstWheelLoadTable) {
  const Eigen::RowVector4d G = paperGains();
  const control::ProductLinearLaw ideal{G, 20, 0}, filtered{G, 20, 3}, leaky{G, 20, 0, 1.0};
  std::printf("| load | paper max Re [1/s] | paper zeta | product max Re | product zeta | product, filter w_c=3/s max Re "
              "| product, leak 1 s max Re | leak zeta |\n");
  for (double load : {1.0, 0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1, 0.05, 0.0}) {
    const control::WheelLoad w{load, kSlipDamping};
    const Eigen::MatrixXd paper = control::paperLoopOnLoad(plantIV(), w, G);
    const Eigen::MatrixXd product = control::productLoopOnLoad(plantIV(), w, ideal);
    const Eigen::MatrixXd filter = control::productLoopOnLoad(plantIV(), w, filtered);
    const Eigen::MatrixXd leak = control::productLoopOnLoad(plantIV(), w, leaky);
    std::printf("| %.2f | %.2f | %.3f | %.2f | %.3f | %.2f | %.2f | %.3f |\n", load, control::largestRealPart(paper),
                control::leastDampingRatio(paper), control::largestRealPart(product),
                control::leastDampingRatio(product), control::largestRealPart(filter), control::largestRealPart(leak),
                control::leastDampingRatio(leak));
    EXPECT_LE(control::largestRealPart(product), control::largestRealPart(paper) + 1e-9) << load;
    if (load > 0) EXPECT_LT(control::largestRealPart(leak), 0) << load;
  }
}

// With a trusted wheel speed the estimate converges on it at the crossover rate: after 1 s at
// w_c = 3/s an initial error keeps exp(-3) of itself (sampled at 1 ms: (1 - 0.003)^1000, within 1 %).
TEST(GroundSpeedEstimator, ConvergesOnATrustedWheelAtTheCrossoverRate) {
  control::GroundSpeedEstimate e{1.0, 0};
  const std::array<control::WheelMotion, 2> wheels{{{2.0, 0}, {2.0, 0}}};
  for (int k = 0; k < 1000; ++k) e = control::nextGroundSpeed(e, 0, wheels, 3, 3, 1e-3);
  EXPECT_NEAR(2.0 - e.speed, std::exp(-3.0), 0.01 * std::exp(-3.0));
}

// A wheel spinning up (relative acceleration beyond the trust limit) does not pull the estimate: it
// follows the accelerometer alone.
TEST(GroundSpeedEstimator, ASpinningWheelDoesNotReadAsVehicleSpeed) {
  control::GroundSpeedEstimate e{1.5, 0};
  for (int k = 0; k < 100; ++k) {
    const double wheel = 1.5 + 0.05 * k;  // 50 m/s² faster than the vehicle
    const std::array<control::WheelMotion, 2> wheels{{{wheel, 50}, {wheel, 50}}};
    e = control::nextGroundSpeed(e, -0.5e-3, wheels, 3, 3, 1e-3);  // the vehicle slows at 0.5 m/s²
  }
  EXPECT_NEAR(e.speed, 1.5 - 0.05, 1e-12);
  EXPECT_NEAR(control::wheelTrust(1.5, 3), 0.5, 1e-12);
}

// A tyre passes a force only by slipping: kappa = F/C_kappa, so rolling at V the wheel runs F·|V|/C_kappa
// ahead of the ground, in either direction of travel, and not at all at rest. The force it passes is
// the torque less what spins the wheel up, over the radius.
TEST(GroundSpeedEstimator, TheTyresSlipIsItsForceOverItsSlipStiffnessTimesTheSpeed) {
  EXPECT_NEAR(control::tyreSlipVelocity(100, 2.0, 7200), 100 * 2.0 / 7200, 1e-15);
  EXPECT_NEAR(control::tyreSlipVelocity(100, -2.0, 7200), 100 * 2.0 / 7200, 1e-15);  // reversing, braked
  EXPECT_EQ(control::tyreSlipVelocity(100, 0.0, 7200), 0.0);
  EXPECT_EQ(control::tyreSlipVelocity(100, 2.0, 0.0), 0.0);  // no model
  EXPECT_NEAR(control::tyreForce(10, 0.14, 5, 0.2), (10 - 0.7) / 0.2, 1e-12);
}

// In steady slip (the vehicle at 2 m/s by the accelerometer, the wheels 1.4 cm/s ahead of it, as a
// tyre of C_kappa = 7200 N passing 50 N needs) the plain filter converges on the wheels, slip and all;
// reading them less the slip the force needs, it stays on the ground speed.
TEST(GroundSpeedEstimator, InSteadySlipTheEstimateStaysOnTheGroundSpeedNotTheWheels) {
  const double V = 2.0, force = 50, C = 7200, wheel = V + force * V / C;
  control::GroundSpeedEstimate plain{V, 0}, corrected{V, 0};
  for (int k = 0; k < 1000; ++k) {
    const std::array<control::WheelMotion, 2> raw{{{wheel, 0}, {wheel, 0}}};
    const double ground = wheel - control::tyreSlipVelocity(force, corrected.speed, C);
    const std::array<control::WheelMotion, 2> less{{{ground, 0}, {ground, 0}}};
    plain = control::nextGroundSpeed(plain, 0, raw, 30, 3, 1e-3);
    corrected = control::nextGroundSpeed(corrected, 0, less, 30, 3, 1e-3);
  }
  EXPECT_NEAR(plain.speed, wheel, 1e-9);
  EXPECT_NEAR(corrected.speed, V, 1e-12);
}

// The share: full below the onset, linear to zero at the limit, only for slip the torque drives (at
// rest, against the 1 m/s floor, the slip ratio is the slip velocity in m/s).
TEST(TractionControl, ShareFallsFromOnsetToLimitInTheDrivenDirectionOnly) {
  const control::TractionLimits l{0.15, 0.35, 1.0, 6};
  EXPECT_DOUBLE_EQ(control::tractionShare(l, 0.1, 0, 0, 1), 1.0);
  EXPECT_NEAR(control::tractionShare(l, 0.25, 0, 0, 1), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(control::tractionShare(l, 0.5, 0, 0, 1), 0.0);
  EXPECT_DOUBLE_EQ(control::tractionShare(l, -0.5, 0, 0, 1), 1.0);   // braked against its slip
  EXPECT_DOUBLE_EQ(control::tractionShare(l, -0.5, 0, 0, -1), 0.0);  // driven backward into it
  EXPECT_NEAR(control::tractionShare(l, 0, 0, 4.5, 1), 0.5, 1e-12);  // spin-up: half between 3 and 6 m/s²
}

// A braking step from 2 m/s: the reference's jerk never exceeds the limit, its deceleration never
// the maximum, and it comes to the target without overshoot.
TEST(JerkLimitedReference, BrakingStepReachesTheTargetSmoothly) {
  const control::JerkLimits l{1.5, 6};
  control::SpeedReference r{2.0, 0, 0};
  const control::SpeedReference target{0, 0, 0};
  double lowest = 2.0;
  for (int k = 0; k < 4000; ++k) {
    const control::SpeedReference next = control::jerkLimited(r, target, l, 1e-3);
    EXPECT_LE(std::abs(next.acceleration - r.acceleration), 6e-3 + 1e-12);
    EXPECT_LE(std::abs(next.acceleration), 1.5 + 1e-12);
    r = next;
    lowest = std::min(lowest, r.speed);
  }
  EXPECT_NEAR(r.speed, 0, 1e-3);
  EXPECT_GT(lowest, -0.01);
  // No shorter than at the full deceleration throughout (v²/2a = 1.33 m); the jerk's onset adds
  // v·a/(2j) = 0.25 m and the first-order end about 0.45 m/s·0.3 s = 0.14 m.
  EXPECT_GT(r.position, 2.0 * 2.0 / 3.0);
  EXPECT_NEAR(r.position, 2.0 * 2.0 / 3.0 + 2.0 * 1.5 / 12.0 + 0.135, 0.1);
}

control::BalanceControllerSettings productSettings() {
  control::BalanceControllerSettings s;
  s.kind = control::ControllerKind::Product;
  s.gains = {-6423, -709, -2215, -409};
  s.rollingRadius = 0.2;
  s.yawGain = 0;
  return s;
}

control::BalanceLaw productLaw() {
  return control::BalanceLaw(productSettings(), control::SpeedSetpoint::external(control::ReferenceProfile(0)),
                             control::ReferenceProfile(0), 10);
}

// A wheel that spins up in the air: the paper's law pushes it harder the faster it spins (its wheel
// speed gain is positive feedback); the product law takes the drive away and brakes it toward the
// estimated ground speed.
TEST(ProductLaw, AWheelSpinningUpIsBrakedTowardTheGroundSpeed) {
  const control::BalanceLaw law = productLaw();
  control::ControllerMemoryValues m;
  control::EventLog log;
  control::SensorReadings in;
  law.sample(in, m, log);  // at rest: the estimate starts at 0
  in.time = 1e-3;
  in.wheelSpeed = {5.0, 0.0};  // the left wheel: 1 m/s at the ground in 1 ms, the vehicle still
  const control::MotorCommands c = law.sample(in, m, log);
  // The left wheel is not trusted (1000 m/s² relative), the right one reads 0: the estimate stays 0
  // and so does the balance torque C. Left: share 0 (1 m/s slip), slip damping -20/2·(1 m/s / 0.2 m)
  // = -50 N·m at the wheel, -5 N·m at the shaft. Right: nothing.
  EXPECT_NEAR(m.product.speedEstimate, 0.0, 1e-12);
  EXPECT_NEAR(c.shaftTorque[sideIndex(Side::Left)], -5.0, 1e-9);
  EXPECT_NEAR(c.shaftTorque[sideIndex(Side::Right)], 0.0, 1e-9);
  // The paper's law on the same readings: +409·(2.5 rad/s mean)/2/10 = +51.1 N·m on each shaft.
  control::BalanceControllerSettings paper = productSettings();
  paper.kind = control::ControllerKind::Paper;
  control::ControllerMemoryValues mp;
  const control::MotorCommands cp =
      control::BalanceLaw(paper, control::SpeedSetpoint::external(control::ReferenceProfile(0)),
                          control::ReferenceProfile(0), 10).sample(in, mp, log);
  EXPECT_NEAR(cp.shaftTorque[sideIndex(Side::Left)], 409 * 2.5 / 2 / 10, 1e-9);
}

// The law reads each wheel less the slip its tyre needed for the torque the law held over the last
// sample (each wheel half of 80 N·m at 0.2 m: 200 N; C_kappa = 15 · 500 N): with the wheels turning
// exactly that much faster than the 2 m/s ground speed, the estimate does not move; without the model
// (tyre_slip_stiffness_per_load = 0) it moves toward the wheels by w_c·T_s of the slip.
TEST(ProductLaw, TheEstimateReadsTheWheelsLessTheSlipOfTheTorqueItCommanded) {
  const double V = 2.0, R = 0.2, torque = 80, load = 500, dt = 1e-3;
  const double slip = control::tyreSlipVelocity(torque / 2 / R, V, 15 * load);
  for (const double stiffness : {15.0, 0.0}) {
    control::BalanceControllerSettings settings = productSettings();
    settings.staticWheelLoad = load;
    settings.wheelSpinInertia = 0.14;
    settings.product.tyreSlipStiffnessPerLoad = stiffness;
    const control::BalanceLaw law(settings, control::SpeedSetpoint::external(control::ReferenceProfile(0)),
                                  control::ReferenceProfile(0), 10);
    control::ControllerMemoryValues m;
    control::EventLog log;
    control::SensorReadings in;
    in.wheelSpeed = {(V + slip) / R, (V + slip) / R};  // steady: no spin-up
    law.sample(in, m, log);
    m.product.speedEstimate = V;
    m.totalTorque = torque;
    m.differentialTorque = 0;
    in.time = dt;
    law.sample(in, m, log);
    const double expected = stiffness > 0 ? V : V + settings.product.crossover * dt * slip;
    EXPECT_NEAR(m.product.speedEstimate, expected, 1e-12) << stiffness;
  }
}

// The obstacle gate (safety_detector.h): a still vehicle keeps it shut; a wheel spinning up against
// it (1000 m/s² relative, past the 3 m/s² the estimator trusts) opens it for obstacle_gate_s from
// that sample.
TEST(ProductLaw, AWheelsTransientOpensTheObstacleGate) {
  const control::BalanceLaw law = productLaw();
  control::ControllerMemoryValues m;
  control::EventLog log;
  control::SensorReadings in;
  law.sample(in, m, log);
  EXPECT_EQ(m.product.obstacleGateUntil, -std::numeric_limits<double>::infinity());
  in.time = 1e-3;
  in.wheelSpeed = {5.0, 0.0};
  law.sample(in, m, log);
  EXPECT_NEAR(m.product.obstacleGateUntil, 1e-3 + control::ProductControllerSettings{}.obstacleGate, 1e-15);
}

// The position reference leaks toward the estimate at 1/position_leak_s while riding: riding at 1 m/s,
// 10 cm ahead of a vehicle the estimate has still, it moves on by the set-point's 1 mm and comes back
// by T_s/tau of the gap in one sample. With the set-point at rest it holds (a slope would otherwise
// pull the parked vehicle downhill with its reference), and so it does once stopped.
TEST(ProductLaw, ThePositionReferenceLeaksTowardTheEstimateWhileRidingAndHoldsAtRestAndWhenStopped) {
  const double tau = control::ProductControllerSettings{}.positionLeak, dt = 1e-3;
  control::EventLog log;
  control::SensorReadings in;
  control::ControllerMemoryValues riding;
  riding.positionReference = 0.1;
  riding.speedReference = 1.0;
  control::BalanceControllerSettings linear = productSettings();
  linear.product.maxSpeedError = 0;  // the leak alone: 1 m/s of speed error would saturate the travel part
  control::BalanceLaw(linear, control::SpeedSetpoint::external(control::ReferenceProfile(1.0)),
                      control::ReferenceProfile(0), 10)
      .sample(in, riding, log);  // the estimate starts at the still vehicle's 0
  EXPECT_NEAR(riding.positionReference, (0.1 + 1.0 * dt) * (1 - dt / tau), 1e-15);

  const control::BalanceLaw law = productLaw();  // the set-point at rest
  control::ControllerMemoryValues m;
  m.positionReference = 0.1;
  for (int k = 0; k <= 1000; ++k) {
    in.time = k * dt;
    law.sample(in, m, log);
  }
  EXPECT_EQ(m.positionReference, 0.1);
  m.mode = control::ControllerMode::Stopped;
  in.time += dt;
  law.sample(in, m, log);
  EXPECT_EQ(m.positionReference, 0.1);
}

// The travel part saturated (product_law.h, 3.): 1 m/s of speed error and 10 cm of position error ask
// for more than a 0.5 m/s speed error alone, |G_4|·0.5/R; the law gives exactly that, and the position
// reference is moved to where the travel part asks no more (back-calculation), so that the next sample
// starts from the bound, not from a position error that went on growing. A small error passes as the
// linear law's.
TEST(ProductLaw, ATravelPartPastTheBoundIsHeldAtItAndThePositionReferenceMovedWithIt) {
  const control::BalanceControllerSettings settings = productSettings();
  const std::array<double, 4>& G = settings.gains;
  const double R = settings.rollingRadius, bound = std::abs(G[3]) * settings.product.maxSpeedError / R;
  const auto travelAfterOneSample = [&](double speed, double gap) {
    control::EventLog log;
    control::SensorReadings in;  // a still, upright vehicle: the estimate starts at 0
    control::ControllerMemoryValues m;
    m.positionReference = gap;
    m.speedReference = speed;
    control::BalanceLaw(settings, control::SpeedSetpoint::external(control::ReferenceProfile(speed)),
                        control::ReferenceProfile(0), 10)
        .sample(in, m, log);
    // What the moved references ask of the vehicle at 0, and the torque given.
    return std::array<double, 2>{G[1] * m.positionReference / R + G[3] * speed / R, m.totalTorque};
  };
  const auto [held, torque] = travelAfterOneSample(1.0, 0.1);
  EXPECT_NEAR(std::abs(held), bound, 1e-9 * bound);
  EXPECT_NEAR(torque, held, 1e-9 * bound);  // upright and still: C is the travel part alone
  const auto [small, smallTorque] = travelAfterOneSample(0.05, 0.0);
  EXPECT_LT(std::abs(small), bound);
  EXPECT_NEAR(smallTorque, small, 1e-9 * bound);
}

TEST(ProductLaw, GainsWithoutPositionFeedbackAreHeldAtTheBoundAndLeaveThePositionReference) {
  // A scenario may give the four gains itself, the position gain 0 among them: the speed term alone is
  // then the travel part, held at the same bound, and there is no position error to move the reference
  // for (dividing by the zero gain would make it infinite).
  control::BalanceControllerSettings settings = productSettings();
  settings.gains[1] = 0;
  const std::array<double, 4>& G = settings.gains;
  const double R = settings.rollingRadius, bound = std::abs(G[3]) * settings.product.maxSpeedError / R;
  control::EventLog log;
  control::SensorReadings in;
  control::ControllerMemoryValues m;
  m.positionReference = 0.1;
  m.speedReference = 1.0;
  control::BalanceLaw(settings, control::SpeedSetpoint::external(control::ReferenceProfile(1.0)),
                      control::ReferenceProfile(0), 10)
      .sample(in, m, log);
  EXPECT_NEAR(std::abs(m.totalTorque), bound, 1e-9 * bound);
  EXPECT_TRUE(std::isfinite(m.positionReference));
}

// After rider_absent the vehicle is still balanced, and the motors are off after the drive-cut delay,
// at rest, with the chassis upright and still and (drive_cut_drift_m_per_s set) the wheels with no
// momentum left to roll it on.
TEST(ProductLaw, DriveIsCutAtRestAfterTheRiderLeavesCountedFromTheLastFootOff) {
  control::BalanceControllerSettings settings = productSettings();
  settings.product.driveCutDrift = 0.01;  // opt-in: the wheels' momentum checked too
  const control::BalanceLaw law(settings, control::SpeedSetpoint::external(control::ReferenceProfile(0)),
                                control::ReferenceProfile(0), 10);
  const double delay = control::ProductControllerSettings{}.driveCutDelay;
  control::ControllerMemoryValues m;
  control::EventLog log;
  control::SensorReadings in;
  in.wheelSpeed = {4.0, 4.0};
  law.sample(in, m, log);
  m.feetOffSince = 0.05;  // both load cells empty from 0.05 s; rider_absent confirms it at 0.1 s
  m.riderless = true;
  in.time = 0.1;
  const control::MotorCommands balancing = law.sample(in, m, log);
  EXPECT_NE(balancing.shaftTorque[0], 0);  // still balancing the vehicle alone
  EXPECT_EQ(m.mode, control::ControllerMode::Riding);
  in.time = 0.05 + delay;
  law.sample(in, m, log);
  EXPECT_EQ(m.mode, control::ControllerMode::Riding);  // still rolling: unpowered it would roll away
  m.mode = control::ControllerMode::Stopped;           // the brake-to-stop has brought it to rest
  in.pitch = 3 * units::kDegree;                       // ... but the chassis still tilted (drive_cut.h)
  in.time += 0.001;
  law.sample(in, m, log);
  EXPECT_EQ(m.mode, control::ControllerMode::Stopped);  // cut now, it would swing and roll the wheels
  in.pitch = 0;
  in.pitchRate = 15 * units::kDegree;                  // upright, but swinging through
  in.time += 0.001;
  law.sample(in, m, log);
  EXPECT_EQ(m.mode, control::ControllerMode::Stopped);
  in.pitchRate = 0;                                    // upright and still, but the wheels still roll:
  in.time += 0.001;                                    // the estimate (no riderless plant here) is 0.8 m/s
  law.sample(in, m, log);
  EXPECT_EQ(m.mode, control::ControllerMode::Stopped);
  in.wheelSpeed = {0, 0};                              // at rest: nothing left to roll it on
  m.product.speedEstimate = 0;
  in.time += 0.001;
  const control::MotorCommands off = law.sample(in, m, log);
  EXPECT_EQ(m.mode, control::ControllerMode::Shutdown);
  EXPECT_EQ(off.shaftTorque[0], 0);
  EXPECT_EQ(off.shaftTorque[1], 0);
  ASSERT_NE(log.first(RunEventKind::PoweredOff), nullptr);
  EXPECT_NEAR(log.first(RunEventKind::PoweredOff)->value, delay + 0.004, 1e-9);  // from the last foot off
}

// The riderless stop is planned once, at the braking's first sample, from the speed estimate then
// (the rider's last push may have sped the vehicle past the set-point the braking started from), and
// kept in the memory: later samples follow that plan whatever the speed does.
TEST(ProductLaw, TheRiderlessStopIsPlannedOnceFromTheEstimatedSpeedAtTheBrakingsStart) {
  control::BalanceControllerSettings s = productSettings();
  const control::PlanarParameters alone{22, 0.0261, -0.0849, 3, 0.07 + 5e-4 * 11.8 * 11.8, 0.2, 9.81, 5e-4, 11.8};
  s.riderlessPlant = alone;
  s.riderlessGains = std::array<double, 4>{-40, 30, -9, 17};
  const control::BalanceLaw law(s, control::SpeedSetpoint::external(control::ReferenceProfile(0)),
                                control::ReferenceProfile(0), 10);
  const control::ProductControllerSettings& ps = s.product;
  const control::RiderlessStop stop(alone, {ps.riderlessStopForwardPitch, ps.riderlessStopBackwardPitch,
                                            ps.riderlessStopRamp, ps.riderlessStopReturnFraction});
  control::ControllerMemoryValues m;
  control::EventLog log;
  control::SensorReadings in;
  in.wheelSpeed = {5.0, 5.0};  // 1 m/s at the 0.2 m radius: the estimate starts there
  law.sample(in, m, log);
  m.riderless = true;
  m.feetOffSince = 0;
  m.mode = control::ControllerMode::Braking;
  m.brakingStartTime = in.time = 1e-3;
  m.brakingStartSpeed = 0.8;  // the reference when the braking started
  law.sample(in, m, log);
  ASSERT_TRUE(m.product.stopPlanned);
  const control::RiderlessStop::Plan plan = m.product.stopPlan;
  EXPECT_NEAR(plan.speed, 1.0, 1e-12);
  EXPECT_NEAR(plan.duration, stop.plan(1.0).duration, 1e-12);
  in.wheelSpeed = {3.0, 3.0};  // slower than planned from here on
  for (int k = 2; k < 200; ++k) {
    in.time = k * 1e-3;
    law.sample(in, m, log);
    EXPECT_EQ(m.product.stopPlan.speed, plan.speed);
    EXPECT_EQ(m.product.stopPlan.duration, plan.duration);
    EXPECT_NEAR(m.speedReference, stop.at(plan, in.time - 1e-3).speed, 1e-12);
  }
}

}  // namespace
}  // namespace ridersim

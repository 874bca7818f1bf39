// SafetyDetector, stepped over controller samples by hand on the smallest system its sensors need (a
// chassis with two wheels, no ground, no driver, no scenario), with a stand-in platform force (a
// scripted function of time) instead of the driver's: it fires once, logs
// the crossing interpolated between the bracketing samples, puts the controller into Braking at the
// sample that sees the trip, and stays quiet for a force that stays just below the threshold. The
// pitch detector likewise, in both directions.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>

#include "control/controller_memory.h"
#include "control/safety_detector.h"
#include "core/simbody.h"
#include "core/units.h"

namespace ridersim {
namespace {

constexpr double kPeriod = 1e-3;         // [s] the controller's samples
constexpr double kStaticForce = 600;     // [N] F_static, an arbitrary standing value
constexpr double kThreshold = 150;       // [N] the paper's rise threshold
constexpr double kPitchLimit = 0.25;     // [rad]
using units::kDegree;  // rad per degree

/// What the detector reads besides the force: a chassis (its pitch, by the IMU) with two wheels on
/// pins (the encoders), and the controller's memory it brakes through. Free in space: the detector
/// realizes the state but no force acts.
struct SensedChassis {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  control::ControllerMemory memory{forces};
  SimTK::MobilizedBody::Free chassis{matter.Ground(), SimTK::Body::Rigid(SimTK::MassProperties(20, SimTK::Vec3(0), SimTK::Inertia(1)))};
  SimTK::MobilizedBody wheels[2] = {wheel(-0.25), wheel(0.25)};
  vehicle::VehicleSensors sensors = makeSensors();

  SimTK::MobilizedBody wheel(double z) {
    return SimTK::MobilizedBody::Pin(chassis, SimTK::Transform(SimTK::Vec3(0, 0, z)),
                                     SimTK::Body::Rigid(SimTK::MassProperties(2, SimTK::Vec3(0), SimTK::Inertia(0.05))),
                                     SimTK::Transform());
  }
  vehicle::VehicleSensors makeSensors() const {
    const double ratios[2] = {1, 1};
    return vehicle::VehicleSensors(chassis, wheels, ratios, 1, 0);
  }
  /// Pitches the chassis (about -z, vehicle_sensors.h).
  void setPitch(SimTK::State& s, double pitch) const {
    chassis.setQToFitRotation(s, SimTK::Rotation(-pitch, SimTK::ZAxis));
  }
};

/// A detector on a SensedChassis whose platform force is `rise(t)` above kStaticForce.
struct DetectorBench {
  std::unique_ptr<SensedChassis> rig = std::make_unique<SensedChassis>();
  std::shared_ptr<control::EventLog> log = std::make_shared<control::EventLog>();
  SimTK::State state = rig->system.realizeTopology();

  // Held by pointer: Simbody's event handlers own a private implementation and are not copyable.
  std::shared_ptr<control::PanicDetectors> record;
  std::unique_ptr<control::SafetyDetector> detector(std::function<double(double)> rise,
                                           std::vector<control::PanicDetectorKind> acting = {control::PanicDetectorKind::Absolute},
                                           std::optional<double> pitchLimit = kPitchLimit, double confirm = 0,
                                           double baseAccelerationMass = 0) {
    control::SafetySettings ss;
    ss.obstacleConfirm = confirm;
    ss.baseAccelerationMass = baseAccelerationMass;
    ss.panic.forceRiseThreshold = kThreshold;
    ss.panic.staticForce = kStaticForce;
    ss.acting = std::move(acting);
    ss.pitchLimit = pitchLimit;
    record = std::make_shared<control::PanicDetectors>(ss.panic);
    return std::make_unique<control::SafetyDetector>(
        rig->system, rig->memory, [rise](const SimTK::State& s) { return kStaticForce + rise(s.getTime()); },
        rig->sensors, ss, kPeriod, log, record);
  }

  /// Calls `d` at the samples t_j = j·kPeriod, j = 0..last, after `pitch(t)` (if given) set the chassis.
  void step(const control::SafetyDetector& d, int last, const std::function<double(double)>& pitch = {}) {
    for (int j = 0; j <= last; ++j) {
      const double t = j * kPeriod;
      state.setTime(t);
      if (pitch) rig->setPitch(state, pitch(t));
      bool terminate = false;
      d.handleEvent(state, 1e-3, terminate);
      EXPECT_FALSE(terminate);  // a trip brakes the vehicle; it never ends the run
    }
  }

  control::ControllerMode mode() const { return rig->memory.mode(state); }

  /// The product controller's obstacle gate, open until `until` [s] (as its law writes it).
  void openObstacleGate(double until) {
    control::ControllerMemoryValues v = rig->memory.values(state);
    v.product.started = true;
    v.product.obstacleGateUntil = until;
    rig->memory.setSampleValues(state, v);
  }
  /// The base's vertical acceleration the product controller read at this sample [m/s²].
  void setBaseAcceleration(double a) {
    control::ControllerMemoryValues v = rig->memory.values(state);
    v.product.started = true;
    v.product.baseVerticalAcceleration = a;
    rig->memory.setSampleValues(state, v);
  }
};

TEST(SafetyDetector, LinearRiseFiresOnceAtTheInterpolatedCrossing) {
  // Guards the trip: once, at the interpolated crossing, braking from the sample that saw it.
  // 100 N above standing, then rising at 3000 N/s from 20.3 ms: the rise reaches 150 N at
  // t* = 20.3 ms + 50 N / 3000 N/s = 36.967 ms, between the samples at 36 and 37 ms. Both lie on the
  // ramp, so the linear interpolation between them is exact (to rounding): the logged time is t*,
  // not the 37 ms sample, 0.03 ms later.
  DetectorBench b;
  const double t0 = 0.0203, slope = 3000;  // also the rate detector's: only the absolute one acts
  const auto rise = [=](double t) { return t < t0 ? 100.0 : 100.0 + slope * (t - t0); };
  const auto d = b.detector(rise);
  b.step(*d, 100);  // to 0.1 s, the force still rising: a second trip would show

  const double tStar = t0 + (kThreshold - 100) / slope, tSample = 0.037;
  ASSERT_EQ(b.log->events().size(), 1u);
  const control::RunEvent& e = b.log->events().front();
  EXPECT_EQ(e.kind, RunEventKind::SafetyTriggerPlatformForce);
  EXPECT_NEAR(e.time, tStar, 1e-12);
  EXPECT_NEAR(e.value, rise(tSample), 1e-9);  // the rise seen at the sample that tripped
  // Braking starts at that sample, from the reference then (standing still: 0 m/s).
  EXPECT_EQ(b.mode(), control::ControllerMode::Braking);
  EXPECT_NEAR(b.rig->memory.brakingStartTime(b.state), tSample, 1e-12);
  EXPECT_DOUBLE_EQ(b.rig->memory.brakingStartSpeed(b.state), 0);
}

TEST(SafetyDetector, CurvedRiseIsLoggedWithinTheInterpolationError) {
  // Guards the interpolation between the two bracketing samples (not the later sample's time).
  // rise = k·(t - t0)², reaching 150 N at t* = 60.5 ms, mid-way between the samples a = 60 ms and
  // b = 61 ms. The chord through the two samples lies above a convex curve by k·(t - a)·(b - t),
  // k·h²/4 at t*, and rises at the chord's slope k·(a + b - 2·t0): it crosses the threshold earlier,
  // by exactly  delta = h² / (8·((a + b)/2 - t0))  = 2.5 µs here, 200 times closer than the sample.
  DetectorBench b;
  const double t0 = 0.010, tStar = 0.0605, h = kPeriod;
  const double k = kThreshold / ((tStar - t0) * (tStar - t0));
  const auto d = b.detector([=](double t) { return t < t0 ? 0.0 : k * (t - t0) * (t - t0); });
  b.step(*d, 80);

  const double delta = h * h / (8 * (tStar - t0));
  ASSERT_EQ(b.log->events().size(), 1u);
  EXPECT_EQ(b.log->events().front().kind, RunEventKind::SafetyTriggerPlatformForce);
  EXPECT_NEAR(b.log->events().front().time, tStar - delta, 1e-12);
  EXPECT_EQ(b.mode(), control::ControllerMode::Braking);
}

TEST(SafetyDetector, StaysQuietJustBelowTheThreshold) {
  // Guards against firing before the threshold is crossed.
  // Rising towards 150 N but levelling off 0.01 N below it: never a trip, the controller rides on.
  DetectorBench b;
  const auto d = b.detector([](double t) { return (kThreshold - 0.01) * (1 - std::exp(-t / 0.02)); });
  b.step(*d, 200);
  EXPECT_TRUE(b.log->events().empty());
  EXPECT_EQ(b.mode(), control::ControllerMode::Riding);
}

// The pitch detector: |pitch| = 0.2 rad + 1.3 rad/s·t passes 0.25 rad at t* = 0.05/1.3 s = 38.46 ms
// (between the 38 and 39 ms samples, linear: interpolated exactly), forward or backward, with the
// platform force at standing.
class PitchBeyondTheLimit : public ::testing::TestWithParam<double> {};

TEST_P(PitchBeyondTheLimit, TripsAtTheInterpolatedCrossing) {
  // Guards the pitch trigger on |pitch|, both signs.
  DetectorBench b;
  const double sign = GetParam(), rate = 1.3;
  const auto pitch = [=](double t) { return sign * (0.2 + rate * t); };
  const auto d = b.detector([](double) { return 0.0; });
  b.step(*d, 60, pitch);

  ASSERT_EQ(b.log->events().size(), 1u);
  const control::RunEvent& e = b.log->events().front();
  EXPECT_EQ(e.kind, RunEventKind::SafetyTriggerPitch);
  EXPECT_NEAR(e.time, (kPitchLimit - 0.2) / rate, 1e-12);
  EXPECT_NEAR(e.value, pitch(0.039) / kDegree, 1e-9);  // the pitch [deg] at the sample that tripped
  EXPECT_EQ(b.mode(), control::ControllerMode::Braking);
}

INSTANTIATE_TEST_SUITE_P(SafetyDetector, PitchBeyondTheLimit, ::testing::Values(1.0, -1.0));

}  // namespace
}  // namespace ridersim

namespace ridersim {
namespace {

// Selectable: a rise at 4000 N/s from 0.3 ms on a 600 N standing force passes the relative detector's
// 20 % (120 N) at 30.3 ms and the absolute 150 N at 37.8 ms. With only the relative detector acting it
// brakes, with its own event, from the sample that saw it (31 ms); the record stops at that action, so
// the absolute detector, which only records, never reaches its crossing. With no detector acting
// (safety disabled) every one records its crossing and none brakes.
TEST(SafetyDetector, OnlyTheSelectedDetectorsActAndEveryDetectorRecords) {
  // Guards which detectors act (the selection) against which only record.
  const auto rise = [](double t) { return 4000 * std::max(0.0, t - 0.0003); };  // 120 N at 30.3 ms, 150 N at 37.8 ms
  {
    DetectorBench b;
    const auto d = b.detector(rise, {control::PanicDetectorKind::Relative});
    b.step(*d, 100);
    ASSERT_EQ(b.log->events().size(), 1u);
    EXPECT_EQ(b.log->events().front().kind, RunEventKind::SafetyTriggerPlatformForceRelative);
    EXPECT_NEAR(b.log->events().front().time, 0.0003 + 120 / 4000.0, 1e-12);
    EXPECT_EQ(b.mode(), control::ControllerMode::Braking);
    EXPECT_NEAR(b.rig->memory.brakingStartTime(b.state), 0.031, 1e-12);
    // The record stops at the action: the absolute detector's crossing (37.8 ms) came after it.
    EXPECT_FALSE(b.record->record(control::PanicDetectorKind::Absolute).fireTime);
    EXPECT_NEAR(b.record->record(control::PanicDetectorKind::Relative).peak, rise(0.031) / kStaticForce, 1e-12);
  }
  {
    DetectorBench b;
    const auto d = b.detector(rise, {}, std::nullopt);
    b.step(*d, 100);
    EXPECT_TRUE(b.log->events().empty());
    EXPECT_EQ(b.mode(), control::ControllerMode::Riding);
    EXPECT_NEAR(*b.record->record(control::PanicDetectorKind::Absolute).fireTime, 0.0003 + 150 / 4000.0, 1e-12);
    EXPECT_NEAR(*b.record->record(control::PanicDetectorKind::Relative).fireTime, 0.0003 + 120 / 4000.0, 1e-12);
    EXPECT_NEAR(b.record->record(control::PanicDetectorKind::Absolute).peak, rise(0.1), 1e-9);
    ASSERT_TRUE(b.record->record(control::PanicDetectorKind::Rate).fireTime);  // 4000 N/s held from 20.3 + 30 ms
  }
}

// The obstacle gate (safety_detector.h). A kerb's impact: 300 N above standing from 36.5 ms to 80 ms,
// then standing again; the product controller sees the wheel's transient 4 ms after the trip and opens
// the gate to 0.3 s. The trip waits its 10 ms confirmation, sees the gate, and is dropped after it:
// the force is back at standing. The record still says the detector would have fired at the impact.
TEST(SafetyDetector, AnObstaclesImpactOpensTheGateAndDoesNotBrake) {
  DetectorBench b;
  const auto impact = [](double t) { return t >= 0.0365 && t < 0.080 ? 300.0 : 0.0; };
  const auto d = b.detector(impact, {control::PanicDetectorKind::Absolute}, std::nullopt, 0.010);
  for (int j = 0; j <= 400; ++j) {
    b.state.setTime(j * kPeriod);
    if (j == 40) b.openObstacleGate(0.3);
    bool terminate = false;
    d->handleEvent(b.state, 1e-3, terminate);
  }
  EXPECT_TRUE(b.log->events().empty());
  EXPECT_EQ(b.mode(), control::ControllerMode::Riding);
  EXPECT_NEAR(*b.record->record(control::PanicDetectorKind::Absolute).fireTime, 0.0365, 1e-12);
}

// A crouch held through an obstacle (300 N from 36.5 ms on, gate to 0.2 s) brakes at the first sample
// after the gate, logged at that sample; without a gate the trip brakes once confirmed (10 ms after
// the sample that saw it, 37 ms), logged at its crossing as always.
TEST(SafetyDetector, ACrouchHeldThroughTheGateBrakesAfterItAndWithoutAGateOnceConfirmed) {
  const auto crouch = [](double t) { return t >= 0.0365 ? 300.0 : 0.0; };
  {
    DetectorBench b;
    const auto d = b.detector(crouch, {control::PanicDetectorKind::Absolute}, std::nullopt, 0.010);
    b.openObstacleGate(0.2);
    b.step(*d, 400);
    ASSERT_EQ(b.log->events().size(), 1u);
    EXPECT_NEAR(b.log->events().front().time, 0.2, 1e-12);
    EXPECT_NEAR(b.rig->memory.brakingStartTime(b.state), 0.2, 1e-12);
  }
  {
    DetectorBench b;
    const auto d = b.detector(crouch, {control::PanicDetectorKind::Absolute}, std::nullopt, 0.010);
    b.step(*d, 100);
    ASSERT_EQ(b.log->events().size(), 1u);
    EXPECT_NEAR(b.log->events().front().time, 0.0365, 1e-12);
    EXPECT_NEAR(b.rig->memory.brakingStartTime(b.state), 0.047, 1e-12);
  }
}

// The base's acceleration (safety_detector.h). A 61.2 kg rider (600 N standing) lifted with the base
// as it climbs a kerb: the base accelerates upward at 3 m/s² for 60 ms and the platform force rises by
// m·a = 183.5 N, past the 150 N threshold. Read less (F_static/g)·a_z nothing is left: no trip, a
// peak of zero. The raw force trips at the first sample. A crouch on a still base (the same 183.5 N
// with a_z = 0) trips either way.
TEST(SafetyDetector, TheBasesOwnAccelerationIsTakenOutOfThePlatformForce) {
  const double g = 9.81, mass = kStaticForce / g, a = 3;
  const auto lifted = [&](double t) { return t >= 0.02 && t < 0.08 ? mass * a : 0.0; };
  const auto run = [&](double compensatedMass, bool baseMoves) {
    auto b = std::make_unique<DetectorBench>();
    const auto d = b->detector(lifted, {control::PanicDetectorKind::Absolute}, std::nullopt, 0, compensatedMass);
    for (int j = 0; j <= 200; ++j) {
      const double t = j * kPeriod;
      b->state.setTime(t);
      b->setBaseAcceleration(baseMoves && t >= 0.02 && t < 0.08 ? a : 0.0);
      bool terminate = false;
      d->handleEvent(b->state, 1e-3, terminate);
    }
    return b;
  };
  const auto compensated = run(mass, true);
  EXPECT_TRUE(compensated->log->events().empty());
  EXPECT_NEAR(compensated->record->record(control::PanicDetectorKind::Absolute).peak, 0, 1e-9);
  const auto raw = run(0, true);
  ASSERT_EQ(raw->log->events().size(), 1u);
  EXPECT_NEAR(raw->log->events().front().time, 0.019 + kPeriod * kThreshold / (mass * a), 1e-12);  // interpolated
  const auto crouch = run(mass, false);
  ASSERT_EQ(crouch->log->events().size(), 1u);
  EXPECT_NEAR(crouch->record->record(control::PanicDetectorKind::Absolute).peak, mass * a, 1e-9);
}

}  // namespace
}  // namespace ridersim

// FaultMonitor on hand-made states of the vehicle alone (no driver, no scenario): a state that is no longer finite is
// "diverged", a chassis pitched or rolled beyond its fall limit or with its base below the ground has "fell",
// and a normal state is nothing; a body faster than the divergence bound is "diverged" even when the
// chassis is also pitched past the limit, while a fall at a physical speed stays "fell"; the handler
// records the first fault only and ends the run.

#include <gtest/gtest.h>

#include <limits>
#include <utility>

#include "../support/vehicle_pose.h"
#include "core/units.h"
#include "sim/fault_monitor.h"
#include "../support/vehicle_alone.h"

namespace ridersim {
namespace {

using test::setPose;
using test::VehiclePose;

constexpr double kFallPitch = 0.3;  // [rad] this test's limit (the scenarios' default is 45°)
constexpr double kFallRoll = 0.4;   // [rad] likewise
constexpr double kDivergedSpeed = 20;  // [m/s] the scenarios' default

struct FaultBench {
  std::unique_ptr<model::Rig> rig = test::vehicleAlone();
  sim::RunFault fault;
  sim::FaultMonitor monitor{*rig, 1e-3, limits(), fault, {"ground", "chassis"}};

  static sim::FaultLimits limits() {
    sim::FaultLimits l;
    l.fallPitch = kFallPitch;
    l.fallRoll = kFallRoll;
    l.divergedSpeed = kDivergedSpeed;
    return l;
  }

  /// The standing vehicle at time `t`, pitched by `pitch`.
  SimTK::State standing(double t, double pitch = 0) const {
    SimTK::State s = rig->restingState(0);
    s.setTime(t);
    setPose(*rig, s, VehiclePose{pitch, 0, 0, 0, 0});
    return s;
  }
  /// The standing vehicle at time `t`, rolled by `roll` about its forward axis (positive leaning
  /// right, vehicle/vehicle_sensors.h) at the axle's resting height: a roll lifts the base's corners
  /// (they lie under the axle, on the vehicle's mid-plane), so only the roll can call this a fall.
  SimTK::State rolled(double t, double roll) const {
    SimTK::State s = standing(t);
    rig->vehicle().chassis().setQToFitRotation(s, SimTK::Rotation(roll, SimTK::XAxis));
    rig->system().realize(s, SimTK::Stage::Velocity);
    return s;
  }
  /// The same, the chassis (and the wheels with it) moving forward at `speed` [m/s].
  SimTK::State moving(double t, double pitch, double speed) const {
    SimTK::State s = standing(t, pitch);
    rig->vehicle().chassis().setUToFitLinearVelocity(s, SimTK::Vec3(speed, 0, 0));
    rig->system().realize(s, SimTK::Stage::Velocity);
    return s;
  }
};

TEST(FaultMonitor, NormalStateIsNoFault) {
  FaultBench b;
  const SimTK::State s = b.standing(1.25, 0.29);  // leaning, but inside the limit
  EXPECT_FALSE(b.monitor.check(s).happened);
  SimTK::State handled = s;
  bool terminate = false;
  b.monitor.handleEvent(handled, 1e-3, terminate);
  EXPECT_FALSE(terminate);
  EXPECT_FALSE(b.fault.happened);
}

TEST(FaultMonitor, NonFiniteCoordinateOrSpeedIsDiverged) {
  FaultBench b;
  SimTK::State s = b.standing(2.5);
  const int lastQ = s.getNQ() - 1;
  s.updQ()[lastQ] = std::numeric_limits<double>::quiet_NaN();
  sim::RunFault f = b.monitor.check(s);  // reads q and u before anything that needs a realized state
  EXPECT_TRUE(f.happened);
  EXPECT_EQ(f.kind, RunEventKind::Diverged);
  EXPECT_DOUBLE_EQ(f.time, 2.5);
  EXPECT_EQ(f.message, "generalized coordinate " + std::to_string(lastQ) + " is not finite");

  SimTK::State t = b.standing(2.75);
  t.updU()[2] = -std::numeric_limits<double>::infinity();
  f = b.monitor.check(t);
  EXPECT_TRUE(f.happened);
  EXPECT_EQ(f.kind, RunEventKind::Diverged);
  EXPECT_DOUBLE_EQ(f.time, 2.75);
  EXPECT_EQ(f.message, "generalized speed 2 is not finite");
}

TEST(FaultMonitor, ABodyFasterThanAnyForceCanDriveItIsDivergedNotFell) {
  // Pitched past the fall limit too, as a diverging run is by the time it is caught: the speed decides.
  FaultBench b;
  const SimTK::State s = b.moving(3.5, kFallPitch + 0.2, -(kDivergedSpeed + 1));
  EXPECT_NEAR(b.monitor.fastestBody(s).first, kDivergedSpeed + 1, 1e-9);
  const sim::RunFault f = b.monitor.check(s);
  EXPECT_TRUE(f.happened);
  EXPECT_EQ(f.kind, RunEventKind::Diverged);
  // The chassis or a wheel (all move alike here): named from the list, or by its index.
  EXPECT_NE(f.message.find(" moves at 21.0 m/s, beyond the 20 m/s"), std::string::npos) << f.message;
  EXPECT_NE(f.message.find("not a fall"), std::string::npos) << f.message;

  // Just inside the bound and upright: nothing; pitched past the limit at a physical speed: a fall.
  EXPECT_FALSE(b.monitor.check(b.moving(3.5, 0, kDivergedSpeed - 0.5)).happened);
  const sim::RunFault fall = b.monitor.check(b.moving(3.5, kFallPitch + 0.2, 3.0));
  EXPECT_TRUE(fall.happened);
  EXPECT_EQ(fall.kind, RunEventKind::Fell);
}

TEST(FaultMonitor, PitchBeyondTheFallLimitHasFallen) {
  FaultBench b;
  for (double pitch : {kFallPitch + 0.01, -(kFallPitch + 0.01)}) {
    const sim::RunFault f = b.monitor.check(b.standing(3.0, pitch));
    EXPECT_TRUE(f.happened) << pitch;
    EXPECT_EQ(f.kind, RunEventKind::Fell);
    EXPECT_DOUBLE_EQ(f.time, 3.0);
    EXPECT_NE(f.message.find("fall limit"), std::string::npos) << f.message;
  }
}

TEST(FaultMonitor, RollBeyondTheFallLimitHasFallenOverThatWheel) {
  // Inside the limit either way: nothing; past it: a fall over the wheel it leans to; on its side
  // (100°, where the discs of the wheels still hold the base clear of the ground): a fall too.
  FaultBench b;
  for (double roll : {kFallRoll - 0.01, -(kFallRoll - 0.01)}) {
    const SimTK::State s = b.rolled(3.0, roll);
    EXPECT_NEAR(b.rig->vehicle().sensors().imu(s).roll, roll, 1e-12);
    EXPECT_FALSE(b.monitor.check(s).happened) << roll;
  }
  const std::pair<double, const char*> cases[] = {
      {kFallRoll + 0.01, "right wheel"}, {-(kFallRoll + 0.01), "left wheel"}, {100 * units::kDegree, "right wheel"}};
  for (const auto& [roll, wheel] : cases) {
    const sim::RunFault f = b.monitor.check(b.rolled(3.0, roll));
    EXPECT_TRUE(f.happened) << roll;
    EXPECT_EQ(f.kind, RunEventKind::Fell);
    EXPECT_NE(f.message.find("chassis roll"), std::string::npos) << f.message;
    EXPECT_NE(f.message.find(wheel), std::string::npos) << f.message;
  }
}

TEST(FaultMonitor, BaseBelowTheGroundHasFallen) {
  // Upright, the bottom of the base is at the axle height plus
  // (platform top above the axle - platform thickness - base height) (vehicle/vehicle_spec.h): put
  // the axle 1 cm too low for that, then 1 cm clear of it.
  FaultBench b;
  const vehicle::VehicleGeometry& g = b.rig->vehicle().spec().geometry;
  const double baseBottom = g.platformTopAboveAxle - g.platformThickness - g.baseHeight;  // [m] from the axle
  const vehicle::VehicleModel& v = b.rig->vehicle();
  for (double clearance : {-0.01, 0.01}) {
    SimTK::State s = b.standing(4.0);
    v.chassis().setQToFitTranslation(s, SimTK::Vec3(0, -baseBottom + clearance, 0));
    b.rig->system().realize(s, SimTK::Stage::Velocity);
    const sim::RunFault f = b.monitor.check(s);
    EXPECT_EQ(f.happened, clearance < 0) << clearance;
    if (clearance < 0) {
      EXPECT_EQ(f.kind, RunEventKind::Fell);
      EXPECT_NE(f.message.find("base touches the ground"), std::string::npos) << f.message;
    }
  }
}

TEST(FaultMonitor, HandlerKeepsTheFirstFaultAndEndsTheRun) {
  FaultBench b;
  SimTK::State first = b.standing(5.0, kFallPitch + 0.05);
  bool terminate = false;
  b.monitor.handleEvent(first, 1e-3, terminate);
  EXPECT_TRUE(terminate);
  ASSERT_TRUE(b.fault.happened);
  EXPECT_EQ(b.fault.kind, RunEventKind::Fell);
  EXPECT_DOUBLE_EQ(b.fault.time, 5.0);

  // A later fault (the handler may be called again before the run stops) does not replace it.
  SimTK::State later = b.standing(5.001, -(kFallPitch + 0.2));
  b.monitor.handleEvent(later, 1e-3, terminate);
  EXPECT_DOUBLE_EQ(b.fault.time, 5.0);
}

}  // namespace
}  // namespace ridersim

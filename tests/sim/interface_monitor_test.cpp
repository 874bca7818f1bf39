// InterfaceMonitor with a stand-in driver (AttachedDriver is an interface): its load cells read what
// the test scripts for each time, on an empty multibody system (Ground only), so the monitor's own
// logic is all that runs: classify each foot on the platform at a sample, log when its state
// changes (not while it stays), with the normal force, and ignore a foot that has stepped off.

#include <gtest/gtest.h>

#include <functional>
#include <memory>

#include "sim/interface_monitor.h"

namespace ridersim {
namespace {

constexpr double kFriction = 0.8;

/// A driver made of two soles whose load cells read `cells(t, side)`; the left foot steps off at `offAt`.
class ScriptedFeet : public model::AttachedDriver {
 public:
  std::function<interface::LoadCellReading(double, Side)> cells;
  double offAt = 1e9;

  model::DriverKind kind() const override { return model::DriverKind::Segmented; }
  double mass() const override { return 70; }
  SimTK::Vec3 centerOfMass(const SimTK::State&) const override { return SimTK::Vec3(0); }
  model::ContactForces contactForces(const SimTK::State& s) const override {
    model::ContactForces c;
    for (Side side : kBothSides) c.cells[sideIndex(side)] = cells(s.getTime(), side);
    return c;
  }
  std::vector<model::JointLoad> jointLoads(const SimTK::State&) const override { return {}; }
  std::vector<model::ActuatedJointState> actuatedJoints(const SimTK::State&) const override { return {}; }
  std::vector<model::JointAngle> jointAngles(const SimTK::State&) const override { return {}; }
  model::FootSupport footSupport() const override {
    model::FootSupport f;
    for (interface::SoleOutline& sole : f.soles) sole = {-0.05, 0.2, 0, 0.05};
    f.frictionCoefficient = kFriction;
    return f;
  }
  bool footOnPlatform(const SimTK::State& s, Side side) const override {
    return side == Side::Right || s.getTime() < offAt;
  }
};

interface::LoadCellReading standing(double normal) {
  interface::LoadCellReading r;
  r.normal = normal;
  r.cop = SimTK::Vec3(0.05, 0, 0);
  return r;
}

/// Runs the monitor on `feet` at 0, 10, ..., 10·last ms, on an empty system, and returns its log.
std::shared_ptr<control::EventLog> sampleEvery10ms(const ScriptedFeet& feet, int last) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::State s = system.realizeTopology();
  auto log = std::make_shared<control::EventLog>();
  const sim::InterfaceMonitor monitor(system, feet, 0.01, log);
  for (int j = 0; j <= last; ++j) {
    s.setTime(j * 0.01);
    bool terminate = false;
    monitor.handleEvent(s, 1e-6, terminate);
  }
  return log;
}

// Guards the change detection and the event kinds: one foot_slip when the right foot's shear passes
// mu·N, one foot_contact_restored when it stands again, one foot_lift_off when the left heel lifts
// (COP past the toe), nothing while a state lasts, and nothing once the left foot has stepped off.
TEST(InterfaceMonitor, LogsEachFootsChangesOfStateOnce) {
  ScriptedFeet feet;
  feet.offAt = 0.545;  // between samples, as every change below
  feet.cells = [](double t, Side side) {
    interface::LoadCellReading r = standing(300);
    if (side == Side::Right && t > 0.095 && t < 0.295) r.shear = SimTK::Vec3(1.2 * kFriction * 300, 0, 0);
    if (side == Side::Left && t > 0.395) r.cop = SimTK::Vec3(0.25, 0, 0);  // beyond the toe: tipping
    if (side == Side::Left && t > 0.595) r.normal = -50;                   // would pull: but it is off
    return r;
  };
  const auto log = sampleEvery10ms(feet, 70);
  ASSERT_EQ(log->events().size(), 3u);
  EXPECT_EQ(log->events()[0].kind, RunEventKind::FootSlip);
  EXPECT_NEAR(log->events()[0].time, 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(log->events()[0].value, 300);
  EXPECT_EQ(log->events()[1].kind, RunEventKind::FootContactRestored);
  EXPECT_NEAR(log->events()[1].time, 0.3, 1e-12);
  EXPECT_EQ(log->events()[2].kind, RunEventKind::FootLiftOff);
  EXPECT_NEAR(log->events()[2].time, 0.4, 1e-12);
  EXPECT_NE(log->events()[2].detail.find("left foot"), std::string::npos);
}

// A foot that rolls onto its toe and then slides as well logs foot_lift_off and then foot_slip (the
// tipping used to hide the slide: scenario E's inner foot), and foot_contact_restored only when it
// stands flat and within friction again.
TEST(InterfaceMonitor, AFootOnItsToeThatSlidesLogsTheSlideToo) {
  ScriptedFeet feet;
  feet.cells = [](double t, Side side) {
    interface::LoadCellReading r = standing(100);
    if (side == Side::Left && t > 0.095 && t < 0.495) r.cop = SimTK::Vec3(0.25, 0, 0);  // on its toe
    if (side == Side::Left && t > 0.195 && t < 0.395) r.shear = SimTK::Vec3(1.3 * kFriction * 100, 0, 0);
    return r;
  };
  const auto log = sampleEvery10ms(feet, 60);
  ASSERT_EQ(log->events().size(), 3u);
  EXPECT_EQ(log->events()[0].kind, RunEventKind::FootLiftOff);
  EXPECT_NEAR(log->events()[0].time, 0.1, 1e-12);
  EXPECT_EQ(log->events()[1].kind, RunEventKind::FootSlip);
  EXPECT_NEAR(log->events()[1].time, 0.2, 1e-12);
  EXPECT_EQ(log->events()[2].kind, RunEventKind::FootContactRestored);
  EXPECT_NEAR(log->events()[2].time, 0.5, 1e-12);  // not at 0.4: still on its toe when the slide ends
}

}  // namespace
}  // namespace ridersim

// DisturbanceMonitor on the vehicle alone with two pushes on its chassis (at 1 s and at 3 s) and the
// controller's memory, no controller: the test moves and pitches the chassis and sets the position
// reference by hand at each sample, so every quantity of the response (sim/disturbance_monitor.h) is
// known: pitch change, offset = distance moved along the heading minus the reference's move, the
// window that ends at the next push, and the settling.

#include <gtest/gtest.h>

#include "control/controller_memory.h"
#include "model/external_forces.h"
#include "sim/disturbance_monitor.h"
#include "../support/vehicle_alone.h"

namespace ridersim {
namespace {

using test::sampleAt;

model::ExternalForceSpec push(double start) {
  model::ExternalForceSpec f;
  f.pulse.start = start;
  f.pulse.hold = 0.1;
  f.pulse.magnitude = 100;
  return f;
}

/// The rig, the memory and the force element, allocated before the topology is realized.
struct PushedVehicle {
  std::unique_ptr<model::Rig> rig = test::vehicleAlone();
  control::ControllerMemory memory{rig->forces()};
  const model::ExternalForces* forces = nullptr;  // owned by the force subsystem
  std::vector<model::ExternalForceSpec> specs{push(1.0), push(3.0)};
  SimTK::State state;
  SimTK::Vec3 restOrigin;  // the chassis origin standing where the run starts [m, Ground]

  PushedVehicle() {
    std::vector<model::AppliedForce> applied;
    for (const model::ExternalForceSpec& f : specs) {
      model::AppliedForce a;
      a.pulse = f.pulse;
      a.body = rig->vehicle().chassis().getMobilizedBodyIndex();
      applied.push_back(a);
    }
    auto* impl = new model::ExternalForces(rig->matter(), rig->forces(), rig->vehicle().chassis().getMobilizedBodyIndex(),
                                    applied);
    forces = impl;
    SimTK::Force::Custom(rig->forces(), impl);
    state = rig->restingState(0);
    restOrigin = rig->vehicle().chassis().getBodyOriginLocation(state);
  }

  /// The chassis `dx` forward of where it stood, pitched by `pitch`, with the position reference at `xRef`.
  void pose(double dx, double pitch, double xRef) {
    const SimTK::MobilizedBody::Free& chassis = rig->vehicle().chassis();
    chassis.setQToFitTransform(state,
                               SimTK::Transform(SimTK::Rotation(-pitch, SimTK::ZAxis), restOrigin + SimTK::Vec3(dx, 0, 0)));
    memory.setReference(state, 0, xRef, 0);
    rig->system().realize(state, SimTK::Stage::Velocity);
  }
};

// Guards the response's measures and its window: the peak pitch change and the travel with their
// times, the final offset, the direction once the force acts, a window closed by the next push, and
// the settling time counted from the last sample outside the band.
TEST(DisturbanceMonitor, MeasuresEachPushFromItsStartUntilTheNext) {
  PushedVehicle v;
  const sim::DisturbanceMonitor monitor(*v.rig, v.memory, *v.forces, v.specs, 1e-3);
  const std::vector<sim::DisturbanceResponse>& out = monitor.responses();
  ASSERT_EQ(out.size(), 2u);
  EXPECT_DOUBLE_EQ(out[0].windowEnd, 3.0);
  EXPECT_DOUBLE_EQ(out[0].end, 1.14);

  v.pose(0, 0, 0);
  sampleAt(monitor, v.state, 0.5);
  EXPECT_FALSE(out[0].observed);
  sampleAt(monitor, v.state, 1.0);
  v.forces->resolveDirection(v.state, 0);  // forward, as the schedule does at the push's start
  EXPECT_TRUE(out[0].observed);
  sampleAt(monitor, v.state, 1.05);  // rising: the direction is read
  EXPECT_NEAR(out[0].direction[0], 1, 1e-12);

  v.pose(0.3, 0.05, 0.1);  // pushed 0.3 m ahead, the reference 0.1 m: offset 0.2 m; pitched 0.05 rad
  sampleAt(monitor, v.state, 1.5);
  v.pose(0.05, 0, 0.1);  // back near the reference: offset -0.05 m, upright
  sampleAt(monitor, v.state, 2.0);
  EXPECT_NEAR(out[0].peakPitch, 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(out[0].peakPitchTime, 1.5);
  EXPECT_NEAR(out[0].travel, 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(out[0].travelTime, 1.5);
  EXPECT_NEAR(out[0].finalOffset, -0.05, 1e-12);
  EXPECT_DOUBLE_EQ(out[0].lastUnsettled, 1.5);
  EXPECT_TRUE(sim::settled(out[0], v.specs[0]));  // 0.5 s in the band: the hold

  v.pose(0.6, 0.1, 0.1);
  sampleAt(monitor, v.state, 3.5);  // the first window has closed: only the second push sees this
  EXPECT_NEAR(out[0].peakPitch, 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(out[0].lastTime, 2.0);
  EXPECT_TRUE(out[1].observed);
  EXPECT_NEAR(out[1].pitch0, 0.1, 1e-12);
  EXPECT_FALSE(sim::settled(out[1], v.specs[1]));
}

}  // namespace
}  // namespace ridersim

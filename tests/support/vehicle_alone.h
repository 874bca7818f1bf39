#pragma once
// Shared by the tests of the run's monitors on their own: the vehicle alone (bodies/vehicle.yaml, no
// driver, no scenario), standing on its tires, moved by hand between the monitor's samples. A
// monitor's handler is called directly on each state: no integration, so every sample is the state
// the test set.

#include <memory>

#include "core/paths.h"
#include "core/simbody.h"
#include "model/rig.h"
#include "vehicle/vehicle_loader.h"

namespace ridersim::test {

/// The shipped vehicle on `ground` (null: flat), riderless.
inline std::unique_ptr<model::Rig> vehicleAlone(std::shared_ptr<const ground::GroundProfile> ground = nullptr) {
  model::RigOptions options;
  options.lumpedDriver = false;
  options.vehicle.ground = std::move(ground);
  return std::make_unique<model::Rig>(vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml")).spec, options);
}

/// Moves the chassis (and so the wheels) to `x` along the ground, `lift` above where `state` had it
/// [m]; realizes `state` to Stage::Velocity.
inline void moveTo(const model::Rig& rig, SimTK::State& state, double x, double lift = 0) {
  const SimTK::MobilizedBody::Free& chassis = rig.vehicle().chassis();
  const SimTK::Vec3 p = chassis.getBodyOriginLocation(state);
  chassis.setQToFitTranslation(state, SimTK::Vec3(x, p[1] + lift, p[2]));
  rig.system().realize(state, SimTK::Stage::Velocity);
}

/// Calls `handler` at time t on `state` (as Simbody would at a sample).
inline void sampleAt(const SimTK::PeriodicEventHandler& handler, SimTK::State& state, double t) {
  state.setTime(t);
  bool terminate = false;
  handler.handleEvent(state, 1e-6, terminate);
}

}  // namespace ridersim::test

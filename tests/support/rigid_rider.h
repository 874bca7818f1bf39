#pragma once
// Shared by the tests of handlers that need a rider's mass on the vehicle but no scenario: the shipped
// vehicle (bodies/vehicle.yaml) with a 1.75 m, 70 kg subject (Winter's table) welded onto its platform
// as one rigid body in the shipped posture (bodies/driver-posture.yaml), and the controller's memory in
// the model's forces. Built from the data files directly, not through a scenario and prepareRun().

#include <memory>

#include "../anthropometry/make_subject.h"
#include "anthropometry/scaling.h"
#include "control/controller_memory.h"
#include "core/paths.h"
#include "model/rig.h"
#include "model/rigid_driver.h"
#include "model/segmented_driver.h"
#include "vehicle/vehicle_loader.h"

namespace ridersim::test {

struct RigidRider {
  std::unique_ptr<model::Rig> rig;
  std::unique_ptr<model::RigidDriver> driver;
  std::unique_ptr<control::ControllerMemory> memory;  ///< allocated before the topology is realized

  /// `options`: the vehicle's (its tires, ground); the driver is always this rigid one.
  explicit RigidRider(model::RigOptions options = {}) {
    options.lumpedDriver = false;
    rig = std::make_unique<model::Rig>(vehicle::loadVehicleSpec(dataPath("bodies/vehicle.yaml")).spec, options);
    const anthropometry::SegmentSet segments =
        anthropometry::scale(anthropometry::test::makeSubject(1.75, 70, "winter"));
    const driver::DriverPosture posture =
        model::balancedPosture(*rig, segments, driver::loadDriverPosture(dataPath("bodies/driver-posture.yaml")));
    driver = std::make_unique<model::RigidDriver>(model::addRigidDriver(*rig, segments, posture));
    memory = std::make_unique<control::ControllerMemory>(rig->forces());
  }
};

}  // namespace ridersim::test

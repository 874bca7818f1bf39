#include "sim/model_builder.h"

#include "model/handlebar_stem.h"
#include "model/rigid_driver.h"
#include "model/segmented_driver.h"

namespace ridersim::sim {

BuiltModel buildModel(const scenario::Scenario& scenario, scenario::ModelInputs inputs) {
  BuiltModel m;
  m.inputs = std::move(inputs);
  const scenario::ModelInputs& in = m.inputs;
  model::RigOptions options;
  if (!in.flatGround()) options.vehicle.ground = std::make_shared<const ground::GroundProfile>(in.ground);
  options.vehicle.tireSet = in.tireSet;
  options.lumpedDriver = false;
  options.vehicle.gear = scenario.simulation.gear;
  m.rig = std::make_unique<model::Rig>(in.vehicle, options);
  try {
    // The posture's ankle solved so that the subject stands with its COM over its feet.
    const driver::DriverPosture posture = model::balancedPosture(*m.rig, in.segments, in.posture);
    if (in.segmented) {
      const scenario::SegmentedDriverInputs& s = *in.segmented;
      auto segmented = std::make_unique<model::SegmentedDriver>(*m.rig, in.segments, posture, s.joints, s.contact,
                                                                s.motion, scenario.driver.stepOff);
      m.disturbances = model::addDisturbances(*m.rig, &segmented->model(), in.segments, scenario.disturbances);
      m.driver = std::move(segmented);
    } else {
      m.driver = std::make_unique<model::RigidDriver>(model::addRigidDriver(*m.rig, in.segments, posture));
      m.disturbances = model::addDisturbances(*m.rig, nullptr, in.segments, scenario.disturbances);
    }
  } catch (const InputError& e) {
    throw scenario::locatedInScenario(e, scenario);
  }
  return m;
}

}  // namespace ridersim::sim

#include "sim/model_builder.h"

#include "model/rigid_driver.h"
#include "vehicle/vehicle_loader.h"

namespace ridersim {

BuiltModel buildModel(const Scenario& scenario) {
  BuiltModel m;
  LoadedVehicle loaded = loadVehicleSpec(scenario.vehicle.file);
  m.vehicle = loaded.spec;
  m.warnings = loaded.warnings;
  m.tireSet = scenario.vehicle.tireSet.empty() ? m.vehicle.defaultTireSet : scenario.vehicle.tireSet;
  m.vehicle.tireSet(m.tireSet);  // throws InputError naming the known sets
  if (scenario.controller.sensors.encoderCountsPerRev)
    m.vehicle.sensors.encoderCountsPerRev = *scenario.controller.sensors.encoderCountsPerRev;

  RigOptions options;
  options.vehicle.tireSet = m.tireSet;
  options.lumpedDriver = true;
  m.rig = std::make_unique<Rig>(m.vehicle, options);
  m.driver = std::make_unique<RigidDriver>(*m.rig);
  return m;
}

}  // namespace ridersim

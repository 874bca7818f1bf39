#pragma once
// The model stage of a run: from a scenario's parameters, its files read (scenario/model_inputs.h), to
// one Simbody system (a Rig) with its driver. Reads no file.

#include <memory>

#include "model/attached_driver.h"
#include "model/disturbances.h"
#include "model/rig.h"
#include "scenario/model_inputs.h"
#include "scenario/scenario.h"

namespace ridersim::sim {

struct BuiltModel {
  scenario::ModelInputs inputs;  ///< what it was built from
  std::unique_ptr<model::Rig> rig;
  std::unique_ptr<model::AttachedDriver> driver;
  model::BuiltDisturbances disturbances;  ///< the scenario's pushes, gusts and payloads in the model
};

/// Assembles the vehicle and the driver the scenario asks for from `inputs`. Throws InputError (located
/// in the scenario) for a posture the subject cannot balance in.
BuiltModel buildModel(const scenario::Scenario& scenario, scenario::ModelInputs inputs);

/// buildModel() on the scenario's own files, read by scenario::loadModelInputs().
inline BuiltModel buildModel(const scenario::Scenario& scenario) {
  return buildModel(scenario, scenario::loadModelInputs(scenario));
}

}  // namespace ridersim::sim

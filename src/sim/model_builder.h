#pragma once
// The model stage of a run: from a Scenario's parameters to one Simbody system (a Rig) with its driver.

#include <memory>
#include <string>
#include <vector>

#include "anthropometry/segment_set.h"
#include "core/diagnostics.h"
#include "ground/ground_spec.h"
#include "model/attached_driver.h"
#include "model/disturbances.h"
#include "model/rig.h"
#include "scenario/scenario.h"
#include "vehicle/vehicle_spec.h"

namespace ridersim::sim {

struct BuiltModel {
  vehicle::VehicleSpec vehicle;               ///< as loaded, SI, the handlebar stem set for this driver
  ground::GroundSpec ground;         ///< as loaded (flat if the scenario names none)
  std::string tireSet;               ///< the tire set in use
  anthropometry::SegmentSet segments;  ///< the subject's driver
  std::unique_ptr<model::Rig> rig;
  std::unique_ptr<model::AttachedDriver> driver;
  /// What the passive joints' stiffnesses of the joints file were multiplied by for this subject's
  /// build and the scenario's `driver.stiffness_scale` (segmented driver; 1 for the rigid one).
  double jointStiffnessFactor = 1;
  std::vector<Diagnostic> warnings;  ///< from the files read on the way
  model::BuiltDisturbances disturbances;    ///< the scenario's pushes, gusts and payloads in the model
};

/// Loads the vehicle (and the driver's files) named by the scenario and assembles the model.
/// Throws InputError for bad files.
BuiltModel buildModel(const scenario::Scenario& scenario);

}  // namespace ridersim::sim

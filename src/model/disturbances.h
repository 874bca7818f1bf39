#pragma once
// The disturbances of a scenario (model/disturbance_spec.h) added to its model: the pushes and gusts
// as one force element (model/external_forces.h), each payload as a welded point mass
// (model/payload.h). Called once the driver is on the vehicle and before the topology is realized.

#include <vector>

#include "anthropometry/segment_set.h"
#include "driver/driver_model.h"
#include "model/disturbance_spec.h"
#include "model/external_forces.h"
#include "model/rig.h"

namespace ridersim::model {

struct BuiltDisturbances {
  const ExternalForces* forces = nullptr;  ///< owned by the force subsystem; null without pushes or gusts
  std::vector<SimTK::MobilizedBodyIndex> payloads;
  double payloadMass = 0;  ///< [kg]
};

/// `driver` is the segmented driver's model (null for a rigid driver, which the loader only lets
/// carry payloads on the vehicle). Throws InputError at the force's `<key>.point` for a landmark the
/// segment does not have.
BuiltDisturbances addDisturbances(Rig& rig, const driver::DriverModel* driver,
                                  const anthropometry::SegmentSet& segments, const DisturbanceSpec& spec);

}  // namespace ridersim::model

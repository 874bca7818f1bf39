#pragma once
// A payload (model/disturbance_spec.h): a point mass welded to a body of the model, a body of its own.
//
// Why a welded body and not the parent's mass properties changed: every Simbody computation (the
// dynamics, the tires' static load, the planar lumping the controller is designed on) sees it as it
// sees any body, while the driver's own segments, its whole-body COM and its joint scaling stay those
// of the person. A Weld mobilizer adds no coordinate: states.csv keeps its columns.

#include "core/simbody.h"
#include "model/rig.h"

namespace ridersim::model {

/// Welds a point mass `mass` [kg] to `parent` at `station` [m, parent frame], drawn as a small box,
/// and returns its body. `onVehicle`: it is carried by the vehicle (chassis, handlebar), so the
/// riderless design counts it (Rig::carriedByVehicle).
SimTK::MobilizedBodyIndex attachPayload(Rig& rig, SimTK::MobilizedBody& parent, const SimTK::Vec3& station, double mass,
                                        bool onVehicle);

}  // namespace ridersim::model

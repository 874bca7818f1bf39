#pragma once
// The vehicle starts at rest (model::Rig::restingState): a kerb may stand right in front of a wheel,
// touching it (eKFV 2.3, "from standstill"), but its corner must not lie inside the wheel. The ground
// file alone cannot tell (ground/ground_loader.h takes any step up ahead of x = 0): this needs the
// wheel's radius and where it rests.

#include "core/simbody.h"
#include "ground/ground_spec.h"
#include "model/rig.h"

namespace ridersim::sim {

/// Throws InputError naming the ground file and the feature's `x_m`, with the smallest x_m the wheels
/// clear, if a step's edge lies inside either wheel's undeformed rim in `resting` (realized to
/// Stage::Position). A step's ramp starts at its edge and rises at most to its height, so a wheel that
/// clears the edge at the step's full height clears the ramp too.
void checkWheelsClearOfEdges(const model::Rig& rig, const SimTK::State& resting, const ground::GroundSpec& ground);

}  // namespace ridersim::sim

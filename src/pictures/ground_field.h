#pragma once
// The ground the tires roll on as the renderer's surface field (render/ground_surface.h): the same
// height function and friction zones (ground/ground_profile.h), so that whatever the ground file holds
// is drawn where the tires meet it.

#include "ground/ground_profile.h"
#include "render/ground_surface.h"

namespace ridersim::pictures {

/// h(x, z) and the friction zones of `ground` (which must outlive the field), zones of the same
/// friction coefficients given one index, so one colour.
render::SurfaceField surfaceFieldOf(const ground::GroundProfile& ground);

}  // namespace ridersim::pictures

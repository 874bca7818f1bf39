#pragma once
// The scene's two directional lights, shared by the OpenGL set-up (renderer.cpp) and the ground's
// baked shading (ground_surface.cpp), so that a face of the ground is shaded as a body's face would be.

#include "core/simbody.h"

namespace ridersim::render {

// Light intensities (fractions of full white) chosen so that a default-grey body facing the key light
// reads light grey and its unlit side still shows its colour.
inline constexpr float kAmbient = 0.30f;
inline constexpr float kKeyDiffuse = 0.70f;
inline constexpr float kKeySpecular = 0.25f;
inline constexpr float kFillDiffuse = 0.28f;

/// The fill light's direction for a key light toward `key` (unit): the mirror image in x and z, lower.
inline SimTK::Vec3 fillDirection(const SimTK::Vec3& key) { return {-key[0], 0.5 * key[1], -key[2]}; }

}  // namespace ridersim::render

#pragma once
// Reads a ground file (bodies/grounds/*.yaml; the format: src/ground/README.md, "Ground: slopes, friction zones, kerbs").
// Percent and the file's units are converted to SI here; every problem of the file is reported at
// once (InputError), with its key.

#include <string>

#include "ground/ground_spec.h"

namespace ridersim::ground {

/// Half the length of the stretch around x = 0 that must be level and plain: the vehicle is placed
/// there at rest on flat ground before the run starts [m].
inline constexpr double kStartStretch = 1.0;

GroundSpec loadGround(const std::string& file);
GroundSpec parseGround(const std::string& text, const std::string& name);

}  // namespace ridersim::ground

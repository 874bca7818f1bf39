#pragma once
// Reads bodies/vehicle.yaml (or any file of that layout) into a VehicleSpec in SI units.

#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "vehicle/vehicle_spec.h"

namespace ridersim::vehicle {

struct LoadedVehicle {
  VehicleSpec spec;
  std::vector<Diagnostic> warnings;  ///< unusual but possible values (e.g. mu_d > mu_s)
};

/// Loads and validates a vehicle file. Throws InputError listing every problem of the file (file,
/// line, key and what was expected) if anything is missing, malformed or out of range.
LoadedVehicle loadVehicleSpec(const std::string& file);

/// The same, from YAML text that stands for the file `name` (tests, fuzzing).
LoadedVehicle parseVehicleSpec(const std::string& text, const std::string& name);

}  // namespace ridersim::vehicle

// libFuzzer target for every file loader. Built once per loader (RIDERSIM_FUZZ_LOADER selects which)
// so that each has its own corpus. A loader may reject any input, but only with InputError: any other
// exception, crash, leak or hang is a bug.

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/diagnostics.h"
#include "core/paths.h"
#include "motion/motion_loader.h"
#include "sim/scenario_loader.h"
#include "vehicle/vehicle_loader.h"

namespace {

void load(const std::string& text) {
#if RIDERSIM_FUZZ_LOADER == 1
  ridersim::parseVehicleSpec(text, "fuzz-vehicle.yaml");
#elif RIDERSIM_FUZZ_LOADER == 2
  ridersim::parseMotionProfile(text, "fuzz-motion.yaml");
#elif RIDERSIM_FUZZ_LOADER == 3
  // Named as if it sat in scenarios/, so that its relative paths resolve to the shipped files.
  static const std::string name = ridersim::dataPath("scenarios/fuzz-scenario.yaml");
  ridersim::parseScenario(text, name);
#else
#error "RIDERSIM_FUZZ_LOADER must select a loader"
#endif
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    load(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const ridersim::InputError&) {
    // Rejected with a diagnostic: the expected outcome for most inputs.
  }
  return 0;
}

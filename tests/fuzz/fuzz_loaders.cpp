// libFuzzer target for every file loader, the `--set` overrides and states.csv. Built once per loader (RIDERSIM_FUZZ_LOADER selects which)
// so that each has its own corpus. A loader may reject any input, but only with InputError: any other
// exception, crash, leak or hang is a bug.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "core/paths.h"

#if RIDERSIM_FUZZ_LOADER == 1
#include "vehicle/vehicle_loader.h"
#elif RIDERSIM_FUZZ_LOADER == 2
#include "motion/motion_loader.h"
#elif RIDERSIM_FUZZ_LOADER == 3
#include "sim/scenario_loader.h"
#elif RIDERSIM_FUZZ_LOADER >= 4 && RIDERSIM_FUZZ_LOADER <= 6
#include "anthropometry/scaling.h"
#elif RIDERSIM_FUZZ_LOADER == 7 || RIDERSIM_FUZZ_LOADER == 8
#include "driver/driver_posture.h"
#elif RIDERSIM_FUZZ_LOADER == 9
#include "interface/interface_spec.h"
#elif RIDERSIM_FUZZ_LOADER == 10
#include "study/population.h"
#elif RIDERSIM_FUZZ_LOADER == 11
#include "core/input_file.h"
#include "sim/scenario_loader.h"
#elif RIDERSIM_FUZZ_LOADER == 12
#include "sim/replay.h"
#endif

namespace {

#if RIDERSIM_FUZZ_LOADER == 4 || RIDERSIM_FUZZ_LOADER == 6
/// A subject inside every shipped table's plausible range, so that an accepted table is also scaled
/// (what a run does with it).
ridersim::anthropometry::Subject typicalSubject() {
  ridersim::anthropometry::Subject s;
  s.height = 1.75;
  s.mass = 70;
  return s;
}
#endif

void load(const std::string& text) {
#if RIDERSIM_FUZZ_LOADER == 1
  ridersim::parseVehicleSpec(text, "fuzz-vehicle.yaml");
#elif RIDERSIM_FUZZ_LOADER == 2
  ridersim::parseMotionProfile(text, "fuzz-motion.yaml");
#elif RIDERSIM_FUZZ_LOADER == 3
  // Named as if it sat in scenarios/, so that its relative paths resolve to the shipped files.
  static const std::string name = ridersim::dataPath("scenarios/fuzz-scenario.yaml");
  ridersim::parseScenario(text, name);
#elif RIDERSIM_FUZZ_LOADER == 4
  namespace a = ridersim::anthropometry;
  static const a::Skeleton skeleton = a::loadSkeleton(ridersim::dataPath("bodies/anthropometry/skeleton.yaml"));
  a::scale(typicalSubject(), a::parseSegmentTable(text, "fuzz-table.yaml"), skeleton);
#elif RIDERSIM_FUZZ_LOADER == 5
  namespace a = ridersim::anthropometry;
  static const a::Skeleton skeleton = a::loadSkeleton(ridersim::dataPath("bodies/anthropometry/skeleton.yaml"));
  a::scale(a::Subject{0, 0, a::Sex::Male, "paper"}, a::parsePaperTable(text, "fuzz-paper.yaml"), skeleton);
#elif RIDERSIM_FUZZ_LOADER == 6
  namespace a = ridersim::anthropometry;
  static const a::SegmentTable table = a::loadSegmentTable(a::tableFile("winter"));
  a::scale(typicalSubject(), table, a::parseSkeleton(text, "fuzz-skeleton.yaml"));
#elif RIDERSIM_FUZZ_LOADER == 7
  ridersim::driver::parseDriverPosture(text, "fuzz-posture.yaml");
#elif RIDERSIM_FUZZ_LOADER == 8
  ridersim::driver::parsePassiveJoints(text, "fuzz-joints.yaml");
#elif RIDERSIM_FUZZ_LOADER == 9
  ridersim::interface::parseDriverInterface(text, "fuzz-interface.yaml");
#elif RIDERSIM_FUZZ_LOADER == 10
  // An accepted population is also sampled, with its own truncation, and its design subjects taken.
  namespace st = ridersim::study;
  const st::Population population = st::parsePopulation(text, "fuzz-population.yaml");
  st::DrawRequest request;
  request.count = 20;
  request.maleShare = population.sexes.count(st::Sex::Male) ? 1 : 0;
  st::drawSubjects(population, request);
  for (const auto& entry : population.sexes) st::percentileSubject(population, entry.first, 5);
#elif RIDERSIM_FUZZ_LOADER == 11
  // `--set` overrides: each line of the input is one "key=value" argument, applied to the shipped
  // scenario A (Document::set, then the whole validation).
  static const std::string file = ridersim::dataPath("scenarios/A-setpoint-still-driver.yaml");
  static const std::string scenario = ridersim::readInputFile(file, ridersim::kMaxYamlBytes, "a YAML file");
  std::vector<ridersim::ScenarioOverride> overrides;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) overrides.push_back(ridersim::parseOverride(line));
  ridersim::parseScenario(scenario, file, overrides);
#elif RIDERSIM_FUZZ_LOADER == 12
  // states.csv as `ridersim render` reads it back, for a model of 3 coordinates (the header says how
  // many were recorded; a mismatch is one more rejection path).
  std::istringstream in(text);
  ridersim::parseStates(in, "fuzz-states.csv", 3);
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

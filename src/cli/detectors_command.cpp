// `ridersim detectors`: the panic detectors judged over several studies that recorded them (scenarios/studies/README.md,
// "Which panic detector?"): false alarms in the normal-riding studies, trips before the panic, misses
// and delays in the panic studies, from each study folder's sweep.csv (study/detector_table.h).

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/commands.h"
#include "report/csv_table.h"
#include "study/detector_table.h"

namespace ridersim::cli {

namespace {

struct DetectorsOptions {
  std::vector<std::string> normal, panic, lightPanic;
  study::DetectorTableSpec spec;
};

/// A study folder's sweep.csv, or the file itself.
study::SweepTable tableOf(const std::string& path) {
  const std::filesystem::path p(path);
  return report::readCsvTable(std::filesystem::is_directory(p) ? (p / "sweep.csv").string() : path);
}

std::vector<study::SweepTable> tablesOf(const std::vector<std::string>& paths) {
  std::vector<study::SweepTable> out;
  for (const std::string& p : paths) out.push_back(tableOf(p));
  return out;
}

std::size_t runsIn(const std::vector<study::SweepTable>& tables) {
  std::size_t n = 0;
  for (const study::SweepTable& t : tables) n += t.empty() ? 0 : t.size() - 1;
  return n;
}

}  // namespace

void addDetectorsCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "detectors", "Judge the panic detectors over studies that recorded them: false alarms, misses, delays");
  cmd->footer("Example: ridersim detectors --normal out/detector-false-alarms-b --panic out/detector-detection\n(after ridersim sweep of scenarios/studies/detector-false-alarms-b.yaml and detector-detection.yaml)");
  auto o = std::make_shared<DetectorsOptions>();
  cmd->add_option("--normal", o->normal, "Study folders (or sweep.csv files) of normal riding")->required();
  cmd->add_option("--panic", o->panic, "Study folders (or sweep.csv files) with a panic")->required();
  cmd->add_option("--light-panic", o->lightPanic,
                  "Panic studies of extra light riders: counted in the light riders' misses only");
  cmd->add_option("--panic-start", o->spec.panicStart, "When the panic begins in the panic studies [s]")
      ->check(CLI::Range(0.0, 3600.0));
  cmd->add_option("--light-mass", o->spec.lightMass, "Riders below this mass are counted apart [kg]")
      ->check(CLI::Range(1.0, 500.0));
  cmd->callback([o] {
    const study::DetectorStudies s{tablesOf(o->normal), tablesOf(o->panic), tablesOf(o->lightPanic)};
    std::cout << fmt::format("{} normal-riding runs in {} studies, {} panic runs in {} (panic at {:g} s), {} runs "
                             "of light riders\n\n",
                             runsIn(s.normal), s.normal.size(), runsIn(s.panic), s.panic.size(), o->spec.panicStart,
                             runsIn(s.lightPanic))
              << study::detectorTableMarkdown(study::detectorTable(s, o->spec), o->spec);
  });
}

}  // namespace ridersim::cli

// ridersim: a human driver on a two-wheeled self-balancing vehicle, simulated with Simbody.
//
// Exit status: 0 success, 1 a simulation that failed (diverged, integrator failure), was interrupted
// or could not write its outputs, 2 bad input (options or files), 3 a run whose vehicle fell (its
// outputs are complete: a finding, not an error), 130 a second Ctrl-C (core/interrupt.h).

#include <exception>
#include <filesystem>
#include <iostream>
#include <string_view>

#include "cli/commands.h"
#include "core/diagnostics.h"
#include "core/interrupt.h"
#include "core/utf8.h"

namespace {
/// A message as it may be printed: what it echoes of the user's input (keys, values, paths) could hold
/// control characters that a terminal would obey.
std::string safe(std::string_view message) { return ridersim::utf8::terminalSafe(message, true); }
}  // namespace

int main(int argc, char** argv) {
  ridersim::installInterruptHandlers();  // first, so that every phase, loading included, can be stopped
  CLI::App app{"ridersim: a human driver on a two-wheeled self-balancing vehicle (Simbody)",
               "ridersim"};
  app.require_subcommand(1);
  app.set_version_flag("--version,-V", std::string("ridersim ") + RIDERSIM_VERSION);
  app.footer("Start with: ridersim scenarios; ridersim run scenarios/D-panic-crouch-safety.yaml\n"
             "Your own subject: ridersim run SCENARIO --set subject.height_m=1.82 --set subject.mass_kg=85\n"
             "Your own copy to edit: ridersim new my-subject --from D-panic-crouch-safety\n"
             "Every command takes --help; every scenario key: ridersim keys");
  ridersim::cli::addDesignCommand(app);
  ridersim::cli::addScaleCommand(app);
  ridersim::cli::addRunCommand(app);
  ridersim::cli::addRenderCommand(app);
  ridersim::cli::addBenchCommand(app);
  ridersim::cli::addSweepCommand(app);
  ridersim::cli::addKeysCommand(app);
  ridersim::cli::addDetectorsCommand(app);
  ridersim::cli::addScenariosCommand(app);
  ridersim::cli::addNewCommand(app);

  // `ridersim help` and `ridersim version`, as the words a new user tries first.
  if (argc == 2 && std::string_view(argv[1]) == "help") {
    std::cout << app.help();
    return 0;
  }
  if (argc == 2 && std::string_view(argv[1]) == "version") {
    std::cout << "ridersim " << RIDERSIM_VERSION << '\n';
    return 0;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << safe(CLI::FailureMessage::simple(&app, e));  // it may echo an argument
    return 2;
  } catch (const ridersim::InputError& e) {
    std::cerr << safe(e.what()) << '\n';
    return 2;
  } catch (const ridersim::cli::VehicleFell& e) {
    std::cerr << safe(e.what()) << '\n';
    return ridersim::cli::kExitFell;
  } catch (const ridersim::SimulationError& e) {
    std::cerr << "simulation failed: " << safe(e.what()) << '\n';
    return 1;
  } catch (const ridersim::IoError& e) {
    std::cerr << "error: " << safe(e.what()) << '\n';
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the user gave that cannot be followed (a loop of links, a folder it may not read): bad
    // input, named, not an internal error.
    std::cerr << "error: '" << safe(e.path1().string()) << "': " << safe(e.code().message()) << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "ridersim: internal error: " << safe(e.what()) << '\n';
    return 1;
  }
  return 0;
}

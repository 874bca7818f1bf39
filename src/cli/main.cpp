// ridersim: a human driver on a two-wheeled self-balancing vehicle, simulated with Simbody.
//
// Exit status: 0 success, 1 a simulation that failed (diverged, integrator failure), was interrupted
// or could not write its outputs, 2 bad input (options or files), 3 a run whose vehicle fell (its
// outputs are complete: a finding, not an error), 130 a second Ctrl-C (core/interrupt.h).

#include <exception>
#include <iostream>
#include <string_view>

#include "cli/commands.h"
#include "core/diagnostics.h"
#include "core/interrupt.h"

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
    app.exit(e);
    return 2;
  } catch (const ridersim::InputError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  } catch (const ridersim::cli::VehicleFell& e) {
    std::cerr << e.what() << '\n';
    return ridersim::cli::kExitFell;
  } catch (const ridersim::SimulationError& e) {
    std::cerr << "simulation failed: " << e.what() << '\n';
    return 1;
  } catch (const ridersim::IoError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "ridersim: internal error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

// ridersim: a human driver on a two-wheeled self-balancing vehicle, simulated with Simbody.
//
// Exit status: 0 success, 1 a simulation that failed (diverged, integrator failure), was interrupted
// or could not write its outputs, 2 bad input (options or files), 3 a run whose vehicle fell (its
// outputs are complete: a finding, not an error), 130 a second Ctrl-C (core/interrupt.h).

#include <exception>
#include <iostream>

#include "cli/commands.h"
#include "core/diagnostics.h"
#include "core/interrupt.h"

int main(int argc, char** argv) {
  ridersim::installInterruptHandlers();  // first, so that every phase, loading included, can be stopped
  CLI::App app{"ridersim: a human driver on a two-wheeled self-balancing vehicle (Simbody)",
               "ridersim"};
  app.require_subcommand(1);
  ridersim::cli::addDesignCommand(app);
  ridersim::cli::addScaleCommand(app);
  ridersim::cli::addRunCommand(app);
  ridersim::cli::addRenderCommand(app);
  ridersim::cli::addBenchCommand(app);
  ridersim::cli::addSweepCommand(app);
  ridersim::cli::addKeysCommand(app);
  ridersim::cli::addDetectorsCommand(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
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

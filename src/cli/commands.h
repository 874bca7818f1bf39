#pragma once
// The ridersim subcommands. Each file adds one subcommand to the CLI11 app; its callback does the
// work and throws InputError (exit 2) or SimulationError (exit 1) on failure, or VehicleFell
// (exit 3) for a run that completed its outputs but whose vehicle fell: a finding, not an error.

#include <stdexcept>

#include <CLI/CLI.hpp>

namespace ridersim::cli {

/// Exit statuses (documented in src/cli/README.md, "Commands" and in main.cpp).
inline constexpr int kExitFell = 3;

/// A run whose vehicle fell: its outputs are written and its verdict printed.
class VehicleFell : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void addDesignCommand(CLI::App& app);
void addRunCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addScaleCommand(CLI::App& app);
void addBenchCommand(CLI::App& app);
void addSweepCommand(CLI::App& app);
void addKeysCommand(CLI::App& app);
void addDetectorsCommand(CLI::App& app);
void addScenariosCommand(CLI::App& app);
void addNewCommand(CLI::App& app);

}  // namespace ridersim::cli

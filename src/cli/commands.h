#pragma once
// The ridersim subcommands. Each file adds one subcommand to the CLI11 app; its callback does the
// work and throws InputError (exit 2) or SimulationError (exit 1) on failure.

#include <CLI/CLI.hpp>

namespace ridersim::cli {

void addDesignCommand(CLI::App& app);
void addRunCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addScaleCommand(CLI::App& app);
void addBenchCommand(CLI::App& app);
void addSweepCommand(CLI::App& app);
void addKeysCommand(CLI::App& app);
void addDetectorsCommand(CLI::App& app);

}  // namespace ridersim::cli

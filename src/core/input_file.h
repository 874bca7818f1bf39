#pragma once
// Reading a file the user named: regular files only, with a size cap, so that a device, a named pipe,
// a folder or a symlink loop is a clear input error (exit 2) instead of a read until memory runs out
// or an internal error.

#include <cstdint>
#include <string>

namespace ridersim {

/// Largest YAML file accepted (scenario, vehicle, motion, tables, populations, studies): 4 MiB. The
/// largest shipped file is about 20 KiB.
constexpr std::uintmax_t kMaxYamlBytes = 4u << 20;
/// Largest CSV a run wrote that is read back (states.csv in `ridersim render`): 2 GiB, above the most a
/// run may record (10^6 samples of the model's coordinates, scenario/scenario_loader.cpp). Rows are read one
/// at a time; only the configurations are kept.
constexpr std::uintmax_t kMaxCsvBytes = std::uintmax_t{2} << 30;

/// Why `path` cannot be read as an input file of at most `maxBytes` bytes, or empty if it can: it must
/// exist and be a regular file once symbolic links are followed (a loop of links, a folder, a named
/// pipe, a device or a socket is refused).
std::string inputFileProblem(const std::string& path, std::uintmax_t maxBytes, const std::string& what);

/// The whole of `path` after the checks of inputFileProblem; throws InputError naming the file.
/// `what` names the kind of file in messages, e.g. "a YAML file".
std::string readInputFile(const std::string& path, std::uintmax_t maxBytes, const std::string& what);

}  // namespace ridersim

#pragma once
// OpenSim motion (.mot, Storage format version 1) writer: a header with the row and column counts and
// "inDegrees", then tab-separated columns starting with time.

#include <string>
#include <vector>

namespace ridersim::report {

struct MotTable {
  std::string name;                      ///< first header line
  bool inDegrees = true;
  std::vector<std::string> columns;      ///< "time" first
  std::vector<std::vector<double>> rows;
};

/// Writes the table atomically to `path`.
void writeMot(const std::string& path, const MotTable& table);

}  // namespace ridersim::report

#pragma once
// Helpers for the simulation tests: fresh folders and reading CSV outputs back.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/scratch_path.h"

namespace ridersim::test {

/// Built with AddressSanitizer (gcc or clang): long numerical tests leave the checks to the Release stage.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

inline std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// An empty folder of this test process (ctest runs tests in parallel processes), not yet created;
/// removed at the end of a program whose tests all passed (support/scratch_path.h).
inline std::string freshFolder(const std::string& name) { return scratchPath(name).string(); }

/// A numeric CSV table with a header row.
class CsvTable {
 public:
  explicit CsvTable(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    std::stringstream header(line);
    for (std::string name; std::getline(header, name, ',');) names_.push_back(name);
    while (std::getline(in, line)) {
      std::stringstream row(line);
      std::vector<double> values;
      for (std::string cell; std::getline(row, cell, ',');) values.push_back(std::stod(cell));
      rows_.push_back(values);
    }
  }
  std::vector<double> column(const std::string& name) const {
    std::size_t k = 0;
    while (k < names_.size() && names_[k] != name) ++k;
    EXPECT_LT(k, names_.size()) << "no column " << name;
    std::vector<double> out;
    if (k == names_.size()) return out;
    for (const auto& r : rows_) out.push_back(r.at(k));
    return out;
  }
  std::size_t rows() const { return rows_.size(); }
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace ridersim::test

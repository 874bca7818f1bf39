#include "study/sweep_table.h"

#include <algorithm>
#include <cstdlib>
#include <optional>

#include "sim/run_status.h"

namespace ridersim::study {

int columnOf(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

int columnStartingWith(const std::vector<std::string>& header, const std::string& prefix) {
  const auto it = std::find_if(header.begin(), header.end(), [&](const std::string& h) { return h.rfind(prefix, 0) == 0; });
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

bool simulated(const std::vector<std::string>& row, int statusColumn) {
  if (statusColumn < 0) return true;
  const std::optional<sim::RunStatus> s = parseName<sim::RunStatus>(row[statusColumn]);
  return s == sim::RunStatus::Complete || s == sim::RunStatus::Fell;
}

bool numberIn(const std::string& cell, double& value) {
  if (cell.empty()) return false;
  char* end = nullptr;
  value = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() + cell.size();
}

}  // namespace ridersim::study

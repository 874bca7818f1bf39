#pragma once
// sweep.csv as text cells (row 0: the header), and the lookups its readers share: a column by name or
// by prefix (the detectors' `<detector>_peak_<unit>`), and whether a row's run was simulated.

#include <string>
#include <vector>

namespace ridersim::study {

using SweepTable = std::vector<std::vector<std::string>>;

/// The column called `name`, or -1.
int columnOf(const std::vector<std::string>& header, const std::string& name);

/// The first column whose name starts with `prefix`, or -1.
int columnStartingWith(const std::vector<std::string>& header, const std::string& prefix);

/// A run that was simulated to its end or to a fall (not one that failed or was interrupted): what it
/// recorded counts. `statusColumn` < 0: every row counts.
bool simulated(const std::vector<std::string>& row, int statusColumn);

/// The cell as a number; empty or not a number: false.
bool numberIn(const std::string& cell, double& value);

/// The cell is a number (numberIn()).
inline bool isNumeric(const std::string& cell) {
  double value = 0;
  return numberIn(cell, value);
}

}  // namespace ridersim::study

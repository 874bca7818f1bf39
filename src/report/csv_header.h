#pragma once
// The header row of a comma-separated file: the column names the plots refer to.

#include <string>
#include <vector>

namespace ridersim::report {

/// The column names of a CSV file with a header row, in order (surrounding blanks and double quotes
/// removed), and whether at least one data row follows it.
struct CsvHeader {
  std::vector<std::string> columns;
  bool hasDataRows = false;

  /// 0-based index of `name`, or -1.
  int indexOf(const std::string& name) const;
};

/// Reads the first line of `path` (and peeks for a data row). Throws InputError (key "input") if the
/// file cannot be opened or its first line is empty.
CsvHeader readCsvHeader(const std::string& path);

}  // namespace ridersim::report

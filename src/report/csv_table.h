#pragma once
// A whole comma-separated file as text cells, RFC 4180 quoting (a cell in double quotes may hold
// commas, line breaks and doubled quotes): what study/sweep_report.cpp writes into sweep.csv.

#include <string>
#include <vector>

namespace ridersim::report {

/// The rows of `text`, each a list of cells; a final line break ends the last row.
std::vector<std::vector<std::string>> parseCsv(const std::string& text);

/// parseCsv() of the file `path` (an input file the user named, at most 64 MiB). Throws InputError
/// naming the file if it cannot be read or has no header row.
std::vector<std::vector<std::string>> readCsvTable(const std::string& path);

}  // namespace ridersim::report

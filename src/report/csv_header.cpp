#include "report/csv_header.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "core/diagnostics.h"

namespace ridersim::report {

namespace {

std::string trimmed(const std::string& text) {
  const char* blanks = " \t\r\n";
  const std::size_t first = text.find_first_not_of(blanks);
  if (first == std::string::npos) return {};
  std::string out = text.substr(first, text.find_last_not_of(blanks) - first + 1);
  if (out.size() >= 2 && out.front() == '"' && out.back() == '"') out = out.substr(1, out.size() - 2);
  return out;
}

}  // namespace

int CsvHeader::indexOf(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

CsvHeader readCsvHeader(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("input", "cannot open CSV file '" + path + "': " + std::strerror(errno));
  std::string line;
  std::getline(in, line);
  if (trimmed(line).empty()) throw InputError("input", "CSV file '" + path + "' has no header row");
  CsvHeader header;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    header.columns.push_back(trimmed(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  std::string row;
  while (std::getline(in, row))
    if (!trimmed(row).empty()) {
      header.hasDataRows = true;
      break;
    }
  return header;
}

}  // namespace ridersim::report

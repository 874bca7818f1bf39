#include "report/csv_table.h"

#include <algorithm>

#include "core/diagnostics.h"
#include "core/input_file.h"

namespace ridersim::report {

std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false, any = false;  // inside quotes; the row has begun
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') cell += text[++i];
      else if (c == '"') quoted = false;
      else cell += c;
      continue;
    }
    any = true;
    if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(std::move(cell));
      cell.clear();
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      row.push_back(std::move(cell));
      cell.clear();
      rows.push_back(std::move(row));
      row.clear();
      any = false;
    } else {
      cell += c;
    }
  }
  if (any) {
    row.push_back(std::move(cell));
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<std::vector<std::string>> readCsvTable(const std::string& path) {
  constexpr std::uintmax_t kMaxTableBytes = 64u << 20;
  const std::string text = readInputFile(path, kMaxTableBytes, "a CSV file");
  // Every table ridersim writes ends its last line; one that does not was cut short, and its last
  // value may be cut too.
  if (!text.empty() && text.back() != '\n') {
    Diagnostic d;
    d.file = path;
    d.line = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
    d.message = "the last line is cut short (no line end): the file is incomplete";
    throw InputError({d});
  }
  std::vector<std::vector<std::string>> rows = parseCsv(text);
  if (rows.empty()) {
    Diagnostic d;
    d.file = path;
    d.key = "input";
    d.message = "expected a CSV file with a header row; it is empty";
    throw InputError({d});
  }
  return rows;
}

}  // namespace ridersim::report

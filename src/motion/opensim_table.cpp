#include "motion/opensim_table.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "core/input_file.h"

namespace ridersim::motion {

namespace {

/// Largest table accepted: a minute of motion capture at 1 kHz with 100 columns is about 10 MiB.
constexpr std::uintmax_t kMaxTableBytes = std::uintmax_t{64} << 20;

struct Token {
  std::string text;
  int column;  ///< 1-based character column
};

/// The whitespace-separated fields of a line (tabs or spaces, as OpenSim and hand-written files use).
std::vector<Token> split(const std::string& line) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i == line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    out.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return out;
}

std::string trimmed(const std::string& s) {
  const auto notSpace = [](unsigned char c) { return !std::isspace(c); };
  const auto b = std::find_if(s.begin(), s.end(), notSpace);
  const auto e = std::find_if(s.rbegin(), s.rend(), notSpace).base();
  return b < e ? std::string(b, e) : std::string();
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::optional<double> parseNumber(const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long long> parseCount(const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || errno == ERANGE || v < 0) return std::nullopt;
  return v;
}

/// `/jointset/knee_r/knee_angle_r/value` -> `knee_angle_r` (OpenSim 4's state names); other labels as written.
std::string coordinateName(const std::string& label) {
  const std::string suffix = "/value";
  if (label.size() > suffix.size() && label[0] == '/' &&
      label.compare(label.size() - suffix.size(), suffix.size(), suffix) == 0) {
    const std::string path = label.substr(0, label.size() - suffix.size());
    return path.substr(path.rfind('/') + 1);
  }
  return label;
}

/// The header's key=value lines that are checked, with their lines.
struct Header {
  std::optional<long long> nRows, nColumns;
  int nRowsLine = 0, nColumnsLine = 0;
  std::optional<bool> inDegrees;
};

class Parser {
 public:
  Parser(const std::string& text, const std::string& file) : file_(file) {
    table_.file = file;
    std::size_t start = 0;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string::npos) end = text.size();
      std::string line = text.substr(start, end - start);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines_.push_back(std::move(line));
      start = end + 1;
    }
  }

  OpenSimTable parse() {
    const std::size_t end = readHeader();
    if (end < lines_.size()) readBody(end + 1);
    diagnostics_.throwIfErrors();
    return std::move(table_);
  }

 private:
  void error(int line, int column, const std::string& message) {
    Diagnostic d;
    d.file = file_;
    d.line = line;
    d.column = column;
    d.message = message;
    diagnostics_.error(d);
  }

  /// Reads the header; returns the index of the endheader line (lines_.size() if there is none).
  std::size_t readHeader() {
    bool sawKey = false;
    for (std::size_t i = 0; i < lines_.size(); ++i) {
      const std::string line = trimmed(lines_[i]);
      const int n = static_cast<int>(i) + 1;
      if (lower(line) == "endheader") {
        if (!header_.inDegrees)
          error(n, 1, "the header does not say whether angles are in degrees: add 'inDegrees=yes' or 'inDegrees=no' "
                      "before endheader");
        return i;
      }
      const std::size_t eq = line.find('=');
      if (eq == std::string::npos) {
        if (!sawKey && i == 0) table_.name = line;  // the name line; other free text is a comment
        continue;
      }
      sawKey = true;
      readHeaderKey(trimmed(line.substr(0, eq)), trimmed(line.substr(eq + 1)), n,
                    static_cast<int>(lines_[i].find('=') + 2));
    }
    error(static_cast<int>(lines_.size()), 1,
          "no 'endheader' line: an OpenSim .mot/.sto table has a header (version=1, nRows=, nColumns=, inDegrees=) "
          "that ends with a line 'endheader', then the column labels and the rows");
    return lines_.size();
  }

  void readHeaderKey(const std::string& key, const std::string& value, int line, int column) {
    const std::string k = lower(key);
    if (k == "version") {
      if (value != "1")
        error(line, column, fmt::format("version={}: ridersim reads OpenSim's Storage format version 1 (the "
                                        "version OpenSim 3 and 4 write in .mot and .sto files)", value));
    } else if (k == "nrows" || k == "ncolumns") {
      const std::optional<long long> count = parseCount(value);
      if (!count) {
        error(line, column, fmt::format("{}={}: expected a whole number", key, value));
        return;
      }
      (k == "nrows" ? header_.nRows : header_.nColumns) = count;
      (k == "nrows" ? header_.nRowsLine : header_.nColumnsLine) = line;
    } else if (k == "indegrees") {
      const std::string v = lower(value);
      if (v != "yes" && v != "no") {
        error(line, column, fmt::format("inDegrees={}: expected yes or no", value));
        return;
      }
      header_.inDegrees = v == "yes";
      table_.inDegrees = v == "yes";
    }
    // Other keys (DataType, OpenSimVersion, ...) say nothing a joint angle needs.
  }

  void readBody(std::size_t first) {
    std::size_t i = first;
    while (i < lines_.size() && trimmed(lines_[i]).empty()) ++i;
    if (i == lines_.size()) {
      error(static_cast<int>(first), 1, "no column labels after endheader (expected 'time' and the coordinates' names)");
      return;
    }
    if (!readLabels(i)) return;
    const std::size_t width = table_.labels.size() + 1;
    table_.values.assign(table_.labels.size(), {});
    table_.valueColumns.assign(table_.labels.size(), {});
    for (++i; i < lines_.size(); ++i) {
      const std::vector<Token> row = split(lines_[i]);
      if (row.empty()) continue;
      readRow(row, static_cast<int>(i) + 1, width);
    }
    checkCounts(width);
  }

  bool readLabels(std::size_t i) {
    const int n = static_cast<int>(i) + 1;
    table_.labelLine = n;
    const std::vector<Token> labels = split(lines_[i]);
    if (lower(labels.front().text) != "time") {
      error(n, labels.front().column,
            fmt::format("the first column is '{}': expected 'time' first, then the coordinates", labels.front().text));
      return false;
    }
    for (std::size_t k = 1; k < labels.size(); ++k) {
      const std::string name = coordinateName(labels[k].text);
      if (table_.find(name) >= 0) {
        error(n, labels[k].column, fmt::format("column '{}' is given twice", name));
        continue;
      }
      table_.labels.push_back(name);
      table_.labelColumns.push_back(labels[k].column);
    }
    return true;
  }

  void readRow(const std::vector<Token>& row, int line, std::size_t width) {
    if (row.size() != width) {
      const Token& last = row.back();
      error(line, row.size() < width ? last.column + static_cast<int>(last.text.size()) : row[width].column,
            fmt::format("{} values on this row for {} columns (time and {} labels on line {})", row.size(), width,
                        width - 1, table_.labelLine));
      return;
    }
    std::vector<double> numbers;
    for (std::size_t k = 0; k < row.size(); ++k) {
      const std::optional<double> v = parseNumber(row[k].text);
      if (!v) {
        error(line, row[k].column, fmt::format("'{}' in column '{}' is not a finite number", row[k].text,
                                               k == 0 ? std::string("time") : table_.labels[k - 1]));
        return;
      }
      numbers.push_back(*v);
    }
    if (!table_.times.empty() && !(numbers[0] > table_.times.back())) {
      error(line, row[0].column, fmt::format("time {:g} s does not come after {:g} s (line {}): times must increase",
                                             numbers[0], table_.times.back(), table_.rowLines.back()));
      return;
    }
    table_.times.push_back(numbers[0]);
    table_.rowLines.push_back(line);
    for (std::size_t k = 1; k < row.size(); ++k) {
      table_.values[k - 1].push_back(numbers[k]);
      table_.valueColumns[k - 1].push_back(row[k].column);
    }
  }

  void checkCounts(std::size_t width) {
    if (diagnostics_.hasErrors()) return;  // a refused row would make the counts disagree too
    if (header_.nRows && *header_.nRows != static_cast<long long>(table_.times.size()))
      error(header_.nRowsLine, 1, fmt::format("nRows={} but the table has {} rows (lines {} to {})", *header_.nRows,
                                              table_.times.size(), table_.rowLines.empty() ? 0 : table_.rowLines.front(),
                                              table_.rowLines.empty() ? 0 : table_.rowLines.back()));
    if (header_.nColumns && *header_.nColumns != static_cast<long long>(width))
      error(header_.nColumnsLine, 1, fmt::format("nColumns={} but line {} labels {} columns (time included)",
                                                 *header_.nColumns, table_.labelLine, width));
  }

  std::string file_;
  std::vector<std::string> lines_;
  Header header_;
  OpenSimTable table_;
  Diagnostics diagnostics_;
};

}  // namespace

int OpenSimTable::find(const std::string& label) const {
  const auto it = std::find(labels.begin(), labels.end(), label);
  return it == labels.end() ? -1 : static_cast<int>(it - labels.begin());
}

OpenSimTable parseOpenSimTable(const std::string& text, const std::string& file) {
  return Parser(text, file).parse();
}

OpenSimTable readOpenSimTable(const std::string& file) {
  return parseOpenSimTable(readInputFile(file, kMaxTableBytes, "an OpenSim .mot/.sto table"), file);
}

bool isOpenSimTableFile(const std::string& file) {
  const std::string l = lower(file);
  const auto endsWith = [&](const char* ext) { return l.size() > 4 && l.compare(l.size() - 4, 4, ext) == 0; };
  return endsWith(".mot") || endsWith(".sto");
}

}  // namespace ridersim::motion

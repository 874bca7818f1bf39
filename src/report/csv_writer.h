#pragma once
// A CSV table written row by row to an OutputFile, with a fixed number format so that the same run
// gives byte-identical files.

#include <string>
#include <vector>

#include "report/output_file.h"

namespace ridersim::report {

/// Significant digits of the tables people read (time series, loads).
inline constexpr int kTableDigits = 9;
/// Significant digits that read back as the very same double (tables replayed exactly, e.g. states.csv).
inline constexpr int kExactDigits = 17;

class CsvWriter {
 public:
  /// Writes the header line. Column names carry their units (e.g. "speed_m_s"). Values are written
  /// with `significantDigits` digits (see formatNumber()).
  CsvWriter(const std::string& path, std::vector<std::string> columns,
            int significantDigits = kTableDigits);

  /// Appends a row; it must have one value per column (throws std::logic_error otherwise).
  void row(const std::vector<double>& values);
  void flush() { file_.flush(); }
  void commit() { file_.commit(); }

  std::size_t rows() const { return rows_; }
  const std::vector<std::string>& columns() const { return columns_; }
  const std::string& path() const { return file_.path(); }

 private:
  OutputFile file_;
  std::vector<std::string> columns_;
  int digits_;
  std::size_t rows_ = 0;
};

/// The number format of every ridersim table: %.<significantDigits>g, NaN written as "nan" and
/// either zero as "0".
std::string formatNumber(double value, int significantDigits = kTableDigits);

}  // namespace ridersim::report

#include "report/csv_writer.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ridersim {

std::string formatNumber(double value, int significantDigits) {
  if (std::isnan(value)) return "nan";
  if (value == 0) return "0";  // also folds -0 into 0, so signs of zero never differ between runs
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*g", significantDigits, value);
  return buffer;
}

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> columns, int significantDigits)
    : file_(path), columns_(std::move(columns)), digits_(significantDigits) {
  std::ostream& out = file_.stream();
  for (std::size_t i = 0; i < columns_.size(); ++i) out << (i ? "," : "") << columns_[i];
  out << '\n';
}

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != columns_.size())
    throw std::logic_error("CSV row of " + std::to_string(values.size()) + " values for " +
                           std::to_string(columns_.size()) + " columns in " + path());
  std::ostream& out = file_.stream();
  for (std::size_t i = 0; i < values.size(); ++i) out << (i ? "," : "") << formatNumber(values[i], digits_);
  out << '\n';
  ++rows_;
}

}  // namespace ridersim

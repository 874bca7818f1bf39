#include "report/csv_writer.h"

#include <cmath>
#include <iterator>
#include <stdexcept>

#include <fmt/format.h>

namespace ridersim::report {

namespace {
// fmt's "g" is C's %g (correctly rounded like glibc's printf) at a fraction of the cost: the recorder
// formats about 200 numbers per sample.
template <class Out>
void appendNumber(Out out, double value, int significantDigits) {
  if (std::isnan(value)) fmt::format_to(out, "nan");
  else if (value == 0) fmt::format_to(out, "0");  // also folds -0 into 0: signs of zero never differ between runs
  else fmt::format_to(out, "{:.{}g}", value, significantDigits);
}
}  // namespace

std::string formatNumber(double value, int significantDigits) {
  std::string out;
  appendNumber(std::back_inserter(out), value, significantDigits);
  return out;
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
  fmt::memory_buffer line;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) line.push_back(',');
    appendNumber(std::back_inserter(line), values[i], digits_);
  }
  line.push_back('\n');
  file_.stream().write(line.data(), static_cast<std::streamsize>(line.size()));
  ++rows_;
}

}  // namespace ridersim::report

#include "report/mot_writer.h"

#include <sstream>
#include <stdexcept>

#include "report/csv_writer.h"
#include "report/output_file.h"

namespace ridersim::report {

void writeMot(const std::string& path, const MotTable& table) {
  std::ostringstream out;
  out << table.name << "\nversion=1\nnRows=" << table.rows.size() << "\nnColumns=" << table.columns.size()
      << "\ninDegrees=" << (table.inDegrees ? "yes" : "no") << "\nendheader\n";
  for (std::size_t i = 0; i < table.columns.size(); ++i) out << (i ? "\t" : "") << table.columns[i];
  out << '\n';
  for (const auto& row : table.rows) {
    if (row.size() != table.columns.size())
      throw std::logic_error(".mot row of " + std::to_string(row.size()) + " values for " +
                             std::to_string(table.columns.size()) + " columns");
    for (std::size_t i = 0; i < row.size(); ++i) out << (i ? "\t" : "") << formatNumber(row[i]);
    out << '\n';
  }
  writeFileAtomically(path, out.str());
}

}  // namespace ridersim::report

#include "report/child_process.h"

#include <fstream>

namespace ridersim::report {

std::string firstLines(const std::string& path, int count) {
  std::ifstream in(path);
  std::string line, out;
  for (int k = 0; k < count && std::getline(in, line);)
    if (!line.empty()) {
      out += (out.empty() ? "" : " | ") + line;
      ++k;
    }
  return out;
}

}  // namespace ridersim::report

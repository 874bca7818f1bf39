#include "core/paths.h"

#include <cstdlib>

namespace ridersim {

std::string dataDirectory() {
  if (const char* fromEnvironment = std::getenv("RIDERSIM_DATA_DIR"); fromEnvironment && *fromEnvironment)
    return fromEnvironment;
  return RIDERSIM_DATA_DIR;
}

std::string dataPath(const std::string& relative) { return dataDirectory() + "/" + relative; }

}  // namespace ridersim

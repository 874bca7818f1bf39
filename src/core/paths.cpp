#include "core/paths.h"

#include <cstdlib>
#include <filesystem>

namespace ridersim {

std::string dataDirectory() {
  if (const char* fromEnvironment = std::getenv("RIDERSIM_DATA_DIR"); fromEnvironment && *fromEnvironment)
    return fromEnvironment;
  return RIDERSIM_DATA_DIR;
}

std::string dataPath(const std::string& relative) { return dataDirectory() + "/" + relative; }

std::string resolveBeside(const std::string& file, const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(file).parent_path() / path).lexically_normal().string();
}

std::string folderNameProblem(const std::string& name) {
  constexpr std::size_t kMaxBytes = 100;
  if (name.empty()) return "is empty";
  if (name.size() > kMaxBytes) return "is longer than " + std::to_string(kMaxBytes) + " bytes";
  if (name.front() == '.') return "starts with '.'";
  if (name.front() == '-') return "starts with '-'";
  for (const char c : name) {
    if (c == '/' || c == '\\') return "holds a path separator ('" + std::string(1, c) + "')";
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return "holds a control character";
  }
  return "";
}

}  // namespace ridersim

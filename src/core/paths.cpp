#include "core/paths.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <optional>

namespace ridersim {

std::string dataDirectory() {
  if (const char* fromEnvironment = std::getenv("RIDERSIM_DATA_DIR"); fromEnvironment && *fromEnvironment)
    return fromEnvironment;
  return RIDERSIM_DATA_DIR;
}

std::string dataPath(const std::string& relative) { return dataDirectory() + "/" + relative; }

namespace {

/// Where `path` would lie in the data folder: without its leading ".." and "." steps, inside the shipped
/// data folder it starts with, else inside scenarios/ (a shipped study names its base scenario as
/// `../D-panic-crouch-safety.yaml` or `../homologation/pothole-5cm.yaml`). Empty: only ".." steps.
std::optional<std::filesystem::path> shippedPart(const std::filesystem::path& path) {
  auto it = path.begin();
  while (it != path.end() && (*it == ".." || *it == ".")) ++it;
  if (it == path.end()) return std::nullopt;
  const std::string first = it->string();
  const bool inShippedFolder =
      std::find(std::begin(kShippedDataFolders), std::end(kShippedDataFolders), first) != std::end(kShippedDataFolders);
  std::filesystem::path rest = inShippedFolder ? "" : "scenarios";
  for (; it != path.end(); ++it) rest /= *it;
  return rest;
}

}  // namespace

std::string resolveBeside(const std::string& file, const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty() || fs::path(path).is_absolute()) return path;
  const fs::path beside = (fs::path(file).parent_path() / path).lexically_normal();
  std::error_code error;
  // Any entry beside the file wins, a dangling link or a loop of links too: its error names it there.
  if (fs::exists(fs::symlink_status(beside, error))) return beside.string();
  if (const auto shipped = shippedPart(fs::path(path))) {
    const fs::path inData = (fs::path(dataDirectory()) / *shipped).lexically_normal();
    if (fs::exists(inData, error)) return inData.string();
  }
  return beside.string();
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

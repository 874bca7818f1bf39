// `ridersim scenarios`: the shipped scenarios, one line each (the file, relative to the data folder,
// and its description), so that a new user sees what can be run without reading the folder.

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/commands.h"
#include "core/diagnostics.h"
#include "core/paths.h"
#include "core/yaml_reader.h"

namespace ridersim::cli {

namespace {

namespace fs = std::filesystem;

/// Every scenario file under the data folder's scenarios/ (studies and test data apart), sorted.
std::vector<fs::path> shippedScenarios() {
  const fs::path root = fs::path(dataDirectory()) / "scenarios";
  std::vector<fs::path> files;
  std::error_code error;
  for (fs::recursive_directory_iterator it(root, error), end; !error && it != end; it.increment(error)) {
    if (it->is_directory() && it->path().filename() == "studies") {
      it.disable_recursion_pending();  // study files, not scenarios
      continue;
    }
    if (it->is_regular_file() && it->path().extension() == ".yaml") files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// The scenario's `description`, or why it cannot be read.
std::string descriptionOf(const fs::path& file) {
  try {
    const yaml::Document doc = yaml::Document::load(file.string());
    const yaml::Node root = doc.root();
    return root.textOr("description", "(no description)");
  } catch (const InputError& e) {
    return std::string("(cannot be read: ") + e.what() + ")";
  }
}

}  // namespace

void addScenariosCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("scenarios", "List the shipped scenarios, one line each");
  cmd->footer("Example: ridersim scenarios; then ridersim run scenarios/D-panic-crouch-safety.yaml");
  cmd->callback([] {
    const fs::path root(dataDirectory());
    const std::vector<fs::path> files = shippedScenarios();
    if (files.empty()) {
      Diagnostic d;
      d.file = (root / "scenarios").string();
      d.message = "no scenario files there (is RIDERSIM_DATA_DIR the ridersim source folder?)";
      throw InputError(std::vector<Diagnostic>{d});
    }
    for (const fs::path& file : files)
      std::cout << fmt::format("{}\n    {}\n", file.lexically_relative(root).generic_string(), descriptionOf(file));
  });
}

}  // namespace ridersim::cli

// `ridersim new NAME --from SOURCE`: a copy of a shipped scenario or study (or any scenario or study
// file) to start one's own from, written as NAME.yaml and checked to load where it is written.
//
// The copy keeps the source's relative paths (`../bodies/vehicle.yaml`, a study's
// `../D-panic-crouch-safety.yaml`): ridersim looks for each beside the file first, then in the data
// folder (core/paths.h resolveBeside), so a copy of shipped data runs anywhere without machine paths
// in it, and a file the user puts beside it under the same relative path is used instead. A comment
// at the top of the copy says so. A copy that does not load where it is written (a user's file whose
// relative paths lead nowhere from there) is removed and the error says why.

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "cli/commands.h"
#include "core/diagnostics.h"
#include "core/input_file.h"
#include "core/paths.h"
#include "core/yaml_reader.h"
#include "scenario/scenario_loader.h"
#include "study/study_loader.h"

namespace ridersim::cli {

namespace {

namespace fs = std::filesystem;

struct NewOptionsCli {
  std::string name;
  std::string from;
};

/// The file `from` names: a file path as it is, else a shipped scenario or study by its name
/// ("D-panic-crouch-safety", "homologation/pothole-5cm", "detector-population") or its path inside
/// the data folder ("scenarios/E-turn.yaml"). Throws InputError naming --from.
fs::path sourceOf(const std::string& from) {
  std::error_code error;
  if (fs::is_regular_file(from, error)) return from;
  const fs::path data(dataDirectory());
  const std::string withYaml = fs::path(from).extension() == ".yaml" ? from : from + ".yaml";
  for (const fs::path& candidate : {data / "scenarios" / withYaml, data / "scenarios/studies" / withYaml, data / withYaml})
    if (fs::is_regular_file(candidate, error)) return candidate.lexically_normal();
  throw InputError("--from", fmt::format("'{}' is neither a file nor a shipped scenario or study (expected a path, or a "
                                         "name as `ridersim scenarios` lists it, e.g. D-panic-crouch-safety, or a study "
                                         "of scenarios/studies/, e.g. detector-population)",
                                         from));
}

/// NAME as the copy's path: NAME.yaml unless it ends in .yaml already.
fs::path targetOf(const std::string& name) {
  const fs::path path = fs::path(name).extension() == ".yaml" ? fs::path(name) : fs::path(name + ".yaml");
  if (const std::string problem = folderNameProblem(path.stem().string()); !problem.empty())
    throw InputError("NAME", fmt::format("'{}': the file's name {} (it becomes the scenario's `name:` and its default "
                                         "output folder out/<name>)",
                                         name, problem));
  return path;
}

/// A study has what varies over its runs; a scenario has none of these keys.
bool isStudy(const fs::path& file) {
  const yaml::Document doc = yaml::Document::load(file.string());
  const yaml::Node root = doc.root();
  for (const char* key : {"grid", "population", "cases", "repetitions"})
    if (root.has(key)) return true;
  return false;
}

/// The source's text with its `name:` set to `name` (added when it has none) and a header saying
/// where it comes from and how its relative paths are found.
std::string copyText(const std::string& source, const fs::path& sourceFile, const std::string& name, const std::string& from) {
  const fs::path data = fs::path(dataDirectory()).lexically_normal();
  const fs::path relative = sourceFile.lexically_normal().lexically_relative(data);
  const bool shipped = !relative.empty() && *relative.begin() != "..";
  std::string header = fmt::format(
      "# Written by `ridersim new {} --from {}` from {}{}.\n"
      "# Relative paths in it are looked for beside this file first, then in ridersim's data folder\n"
      "# (the source tree, or $RIDERSIM_DATA_DIR): `../bodies/vehicle.yaml` is the shipped vehicle until you put\n"
      "# your own at that path beside this file. Every key: `ridersim keys`.\n#\n",
      name, from, shipped ? relative.generic_string() : sourceFile.string(), shipped ? " (shipped)" : "");
  std::istringstream lines(source);
  std::string body, line;
  bool named = false;
  while (std::getline(lines, line)) {
    if (line.rfind("name:", 0) == 0) {  // the top-level key only: nested ones are indented
      line = "name: " + name;
      named = true;
    }
    body += line + "\n";
  }
  return header + (named ? "" : "name: " + name + "\n") + body;
}

/// Writes `text` to a new file `path`; an existing one is never replaced.
void writeNew(const fs::path& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0 && errno == EEXIST)
    throw InputError("NAME", fmt::format("'{}' exists already: ridersim new never overwrites (choose another name, or "
                                         "remove it first)",
                                         path.string()));
  if (fd < 0 && errno == ENOENT)
    throw InputError("NAME", fmt::format("'{}': its folder does not exist (create it first)", path.string()));
  if (fd < 0) throw IoError(path.string(), fmt::format("cannot create the file: {}", std::strerror(errno)));
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n <= 0) {
      const int saved = errno;
      ::close(fd);
      fs::remove(path);
      throw IoError(path.string(), fmt::format("cannot write the file: {}", std::strerror(saved)));
    }
    written += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) throw IoError(path.string(), fmt::format("cannot write the file: {}", std::strerror(errno)));
}

/// Loads the copy where it is: a scenario whole, a study with its base scenarios.
void checkLoads(const fs::path& copy, bool study) {
  if (!study) {
    scenario::loadScenario(copy.string());
    return;
  }
  const study::StudySpec spec = study::loadStudy(copy.string());
  if (!spec.scenarioFile.empty()) scenario::loadScenario(spec.scenarioFile);
  for (const study::StudyCase& c : spec.cases) scenario::loadScenario(c.scenarioFile);
}

}  // namespace

void addNewCommand(CLI::App& app) {
  auto options = std::make_shared<NewOptionsCli>();
  CLI::App* cmd = app.add_subcommand("new", "Write a copy of a shipped scenario or study to start your own from");
  cmd->footer("Examples:\n"
              "  ridersim new my-subject --from D-panic-crouch-safety     # writes my-subject.yaml\n"
              "  ridersim run my-subject.yaml --set subject.mass_kg=45\n"
              "  ridersim new my-study --from detector-population        # a study: ridersim sweep my-study.yaml\n"
              "The copy runs where it is written: its relative paths fall back to the shipped data.\n"
              "An existing file is never overwritten (exit status 2).");
  cmd->add_option("name", options->name, "The copy: NAME.yaml (a path; its file name becomes the scenario's name)")
      ->required();
  cmd->add_option("--from", options->from,
                  "A shipped scenario or study by name (as `ridersim scenarios` lists it) or any scenario or study file")
      ->required();
  cmd->callback([options] {
    const fs::path source = sourceOf(options->from);
    const fs::path target = targetOf(options->name);
    const bool study = isStudy(source);
    const std::string text = readInputFile(source.string(), kMaxYamlBytes, "a scenario or study file");
    writeNew(target, copyText(text, source, target.stem().string(), options->from));
    try {
      checkLoads(target, study);
    } catch (const InputError& e) {
      fs::remove(target);
      throw InputError(target.string(), fmt::format("the copy of {} does not load where it was written, so it was "
                                                    "removed (its relative paths lead nowhere from there: copy the "
                                                    "files they name beside it, or make them absolute):\n{}",
                                                    source.string(), e.what()));
    }
    std::cout << fmt::format("wrote {} (a copy of the {} {})\n  {:<8} ridersim {} {}\n", target.string(),
                             study ? "study" : "scenario", source.string(), "run it:", study ? "sweep" : "run",
                             target.string());
  });
}

}  // namespace ridersim::cli

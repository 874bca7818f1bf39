#include "report/run_folder.h"

#include <filesystem>
#include <system_error>

#include "core/diagnostics.h"
#include "report/output_file.h"

namespace ridersim {

namespace fs = std::filesystem;

const std::vector<std::string>& RunFolder::outputNames() {
  static const std::vector<std::string> names{
      "summary.json", "timeseries.csv", "joint_loads.csv", "events.csv", "joint_angles.mot",
      "report.html",  "states.csv"};
  return names;
}

void createWritableFolder(const std::string& path, const std::string& key) {
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec || !fs::is_directory(path))
    throw InputError(key, "cannot create the output folder '" + path + "': " +
                              (ec ? ec.message() : std::string("a file of that name is in the way")));
  // Probe: the folder must be writable before any long work starts.
  const std::string probe = (fs::path(path) / ".ridersim-write-test").string();
  try {
    OutputFile test(probe);
    test.commit();
  } catch (const InputError& e) {
    throw InputError(key, e.diagnostics().front().message);
  }
  fs::remove(probe, ec);
}

RunFolder::RunFolder(std::string path) : path_(std::move(path)) {
  createWritableFolder(path_, "--out");
  std::error_code ec;
  // Remove the previous run, summary first so that a half-cleaned folder never looks complete.
  for (const std::string& name : outputNames()) {
    fs::remove(file(name), ec);
    fs::remove(file(name + ".part"), ec);
  }
  for (const char* folder : {"plots", "snapshots", "frames"}) fs::remove_all(file(folder), ec);
}

std::string RunFolder::file(const std::string& name) const { return (fs::path(path_) / name).string(); }

std::string RunFolder::subfolder(const std::string& name) const {
  const fs::path p = fs::path(path_) / name;
  std::error_code ec;
  fs::create_directories(p, ec);
  if (ec) throw InputError("--out", "cannot create '" + p.string() + "': " + ec.message());
  return p.string();
}

}  // namespace ridersim

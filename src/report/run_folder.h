#pragma once
// The folder of one run: created if needed, checked writable, and emptied of a previous run's results
// before anything is written, so two runs never mix. summary.json is removed first and written last:
// a folder with a summary.json holds one whole run.

#include <string>
#include <vector>

namespace ridersim {

/// Creates `path` (and parents) and checks that a file can be written in it. Throws InputError naming
/// `key` and the folder if either fails.
void createWritableFolder(const std::string& path, const std::string& key);

class RunFolder {
 public:
  /// Creates `path` (and parents) and removes a previous run's outputs from it. Throws InputError
  /// naming the folder if it cannot be created or written.
  explicit RunFolder(std::string path);

  const std::string& path() const { return path_; }
  /// `name` inside the folder.
  std::string file(const std::string& name) const;
  /// A subfolder, created on demand.
  std::string subfolder(const std::string& name) const;

  /// The names a run writes (a previous run's copies, and their ".part" files, are removed).
  static const std::vector<std::string>& outputNames();

 private:
  std::string path_;
};

}  // namespace ridersim

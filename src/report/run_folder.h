#pragma once
// The folder of one run, as a reader sees it: either the whole of one run or, for the milliseconds of
// a switch, no summary.json; never a mix of two runs, and never anything touched but the run's own
// files.
//
// - The folder is locked for the life of the RunFolder (report/folder_lock.h): a second run into it
//   stops at once with the holder's name.
// - A run is written into a staging folder inside it (.ridersim-staging/), so that the previous run
//   stays whole, and readable, until the new one is complete or has failed honestly (its summary says
//   how). commit() then switches it in: summary.json is removed first and put back last, the staged
//   files are renamed into place (each rename atomic), and what the previous run wrote that the new one
//   did not is deleted.
// - What a run wrote is listed in the folder's manifest (.ridersim-manifest). Only files listed there
//   are ever replaced or deleted: a user's own files in the folder stay, and a folder that holds, under
//   a name a run writes, a file no run wrote there is refused before the run starts.
// - A RunFolder destroyed without commit() (an exception, bad input found late) removes its staging
//   folder and leaves the previous run as it was.

#include <set>
#include <string>
#include <vector>

#include "report/folder_lock.h"

namespace ridersim::report {

class RunFolder {
 public:
  /// Creates (if needed) and locks `path`, checks that it holds no foreign file under a run's output
  /// names, and starts a fresh staging folder. Throws InputError naming `key` and the folder.
  explicit RunFolder(std::string path, const std::string& key = "--out");
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  /// The run folder itself.
  const std::string& path() const { return path_; }
  /// The staging folder, where the new run's files are written until commit().
  const std::string& stagingPath() const { return staging_; }
  /// `name` in the staging folder.
  std::string file(const std::string& name) const;
  /// Where a staged file will be once switched in: the name to show a user for `stagedPath`.
  std::string finalPath(const std::string& stagedPath) const;
  /// A subfolder of the staging folder, created on demand. Throws IoError if it cannot be.
  std::string subfolder(const std::string& name) const;

  /// Switches the staged run in (see above). Throws IoError naming the file that could not be moved.
  void commit();
  bool committed() const { return committed_; }

  /// The top-level names a run writes (files, their ".part" forms, and folders).
  static const std::vector<std::string>& outputNames();
  static constexpr const char* kStagingName = ".ridersim-staging";
  static constexpr const char* kManifestName = ".ridersim-manifest";

 private:
  void refuseForeignOutputs(const std::string& key) const;
  void removeStaging() const;

  std::string path_;
  FolderLock lock_;
  std::string staging_;
  std::set<std::string> previous_;  ///< files the previous run wrote (relative paths)
  bool committed_ = false;
};

/// Creates `path` (and parents) and checks that a file can be written in it (a folder of pictures,
/// a study's results). Throws InputError naming `key` and the folder if either fails.
void createWritableFolder(const std::string& path, const std::string& key);

/// Adds `files` (paths relative to `folder`) to the manifest of a locked run folder: files another
/// command (ridersim render) wrote into a run's folder, so that the next run may replace them.
void addToManifest(const FolderLock& folder, const std::vector<std::string>& files);

}  // namespace ridersim::report

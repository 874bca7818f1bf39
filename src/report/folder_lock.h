#pragma once
// Exclusive use of an output folder by one ridersim process: two runs (or a run and a `render`, or
// two studies) into one folder would mix their files. The lock is an advisory flock(2) on
// <folder>/.ridersim-lock, which the kernel releases when the process ends, however it ends (kill -9
// included), so a stale lock never blocks the next run. The file holds a line naming the holder
// (process id, command line, start time) for the message a second process gets.

#include <string>

namespace ridersim::report {

class FolderLock {
 public:
  /// Creates `folder` (and its parents) if needed and locks it, without waiting. Throws InputError
  /// naming `key` and the folder if it cannot be created or written, or if another process holds it
  /// (the message names that process).
  FolderLock(std::string folder, const std::string& key);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  const std::string& folder() const { return folder_; }

  /// The name of the lock file inside a locked folder.
  static constexpr const char* kFileName = ".ridersim-lock";

 private:
  std::string folder_;
  int fd_ = -1;
};

}  // namespace ridersim::report

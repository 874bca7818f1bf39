#pragma once
// How `ridersim run` shows its progress on stderr: each phase as it starts and, for the long ones
// (simulating, the film's frames), how far they have come — on a terminal a percentage redrawn in
// place, elsewhere (a log file, a pipe) a line every 10 %, so that a log is not flooded.

#include <ostream>
#include <string>

namespace ridersim::cli {

class ProgressPrinter {
 public:
  /// `terminal`: the stream is a terminal (isatty), where a line can be redrawn.
  ProgressPrinter(std::ostream& out, bool terminal) : out_(out), terminal_(terminal) {}
  ~ProgressPrinter() { finishLine(); }

  /// A phase starts ("simulating", "writing", "drawing").
  void phase(const char* name);
  /// `done` of `total` of `task` is finished (ProgressListener).
  void progress(const char* task, double done, double total);

 private:
  void finishLine();

  std::ostream& out_;
  bool terminal_;
  bool lineOpen_ = false;  ///< a percentage is on the terminal's current line
  std::string task_;
  int shown_ = -1;         ///< the last percentage shown for task_
};

}  // namespace ridersim::cli

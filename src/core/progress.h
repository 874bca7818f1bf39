#pragma once
// Progress of a long task (the simulation, the film's frames), told to whoever shows it: the command
// line draws a percentage, a study's log a line every few per cent. The simulation and the pictures
// only count; how progress is shown is the caller's.

#include <functional>

namespace ridersim {

/// Told that `done` of `total` is finished, in the task's own unit (simulated seconds, film frames);
/// `task` names it ("simulating", "film"). May be empty.
using ProgressListener = std::function<void(const char* task, double done, double total)>;

}  // namespace ridersim

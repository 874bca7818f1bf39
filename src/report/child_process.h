#pragma once
// What the tools a run calls (gnuplot, ffmpeg) share: spawn file actions that are always destroyed,
// and the first lines of a tool's error output, to quote in a message.

#include <spawn.h>

#include <string>

namespace ridersim::report {

/// posix_spawn file actions, destroyed however the caller returns.
struct SpawnActions {
  posix_spawn_file_actions_t actions;
  SpawnActions() { posix_spawn_file_actions_init(&actions); }
  ~SpawnActions() { posix_spawn_file_actions_destroy(&actions); }
  SpawnActions(const SpawnActions&) = delete;
  SpawnActions& operator=(const SpawnActions&) = delete;
};

/// The first `count` non-empty lines of the file at `path`, joined by " | " (empty if unreadable).
std::string firstLines(const std::string& path, int count);

}  // namespace ridersim::report

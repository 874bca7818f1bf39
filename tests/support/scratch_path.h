#pragma once
// Where a test writes what a person may want to read when it fails: a path under the test program's
// temporary directory, named with the process id so that tests running in parallel do not share it.
// Nothing is created. When the program ends with every test passed, each path handed out is removed,
// with the files beside it named after it (`<path>.vehicle.yaml`, a variant of a data file a test
// writes for its run); a failing program leaves them all. RIDERSIM_KEEP_TEST_OUTPUTS=1 keeps them
// after a pass as well. Without this every ctest run left its runs' outputs behind (gigabytes).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace ridersim::test {

namespace scratch_detail {

struct Registry {
  std::mutex mutex;
  std::vector<std::filesystem::path> paths;
};

inline Registry& registry() {
  static Registry r;
  return r;
}

/// The path and every entry beside it whose name is the path's name followed by a dot.
inline void removeWithSiblings(const std::filesystem::path& p) {
  std::error_code ignored;
  std::filesystem::remove_all(p, ignored);
  const std::string prefix = p.filename().string() + ".";
  for (const auto& e : std::filesystem::directory_iterator(p.parent_path(), ignored))
    if (e.path().filename().string().rfind(prefix, 0) == 0) std::filesystem::remove_all(e.path(), ignored);
}

inline void removeIfPassed() {
  const char* keep = std::getenv("RIDERSIM_KEEP_TEST_OUTPUTS");
  if ((keep && std::string(keep) == "1") || !::testing::UnitTest::GetInstance()->Passed()) return;
  std::lock_guard<std::mutex> lock(registry().mutex);
  for (const std::filesystem::path& p : registry().paths) removeWithSiblings(p);
}

}  // namespace scratch_detail

/// TempDir()/ridersim_<name>_<pid>, removed (if it exists) before it is returned, and at the program's
/// end, with its siblings, if every test passed. (Its siblings stay until then: a test may write one
/// beside a path and ask for the same path again for its run.)
inline std::filesystem::path scratchPath(const std::string& name) {
  // Built before the exit handler is registered, the test runner outlives it.
  static const bool registered = [] {
    ::testing::UnitTest::GetInstance();
    scratch_detail::registry();
    return std::atexit(scratch_detail::removeIfPassed) == 0;
  }();
  (void)registered;
  const std::filesystem::path p =
      std::filesystem::path(::testing::TempDir()) / ("ridersim_" + name + "_" + std::to_string(::getpid()));
  std::error_code ignored;
  std::filesystem::remove_all(p, ignored);
  std::lock_guard<std::mutex> lock(scratch_detail::registry().mutex);
  scratch_detail::registry().paths.push_back(p);
  return p;
}

}  // namespace ridersim::test

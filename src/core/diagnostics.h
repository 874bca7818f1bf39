#pragma once
// Errors and warnings about user input, with enough context to fix the input without reading code:
// the file, the line and column where yaml-cpp gives one, the key path, and what was expected.

#include <stdexcept>
#include <cstddef>
#include <string>
#include <unordered_set>
#include <vector>

namespace ridersim {

/// One problem found in a user's input.
struct Diagnostic {
  enum class Severity { Warning, Error };
  Severity severity = Severity::Error;
  std::string file;     ///< path as the user gave it; empty for command-line input
  int line = 0;         ///< 1-based; 0 when unknown
  int column = 0;       ///< 1-based; 0 when unknown
  std::string key;      ///< dotted key path, e.g. "tires.sets.default.radius_m"
  std::string message;  ///< what is wrong and what was expected

  /// "file:line:col: error: key: message" (parts that are unknown are left out).
  std::string format() const;
};

/// Collects the diagnostics of one input so that all of its problems are reported together.
/// A diagnostic that repeats one already recorded (same place, key and message) is dropped: several
/// reads can meet the same cause. Past kMaxListed errors (and as many warnings) the rest are counted, not kept: a file with 300 000
/// bad values is reported at once, its first problems listed and "and N more" after them.
class Diagnostics {
 public:
  static constexpr std::size_t kMaxListed = 100;

  void error(Diagnostic d);
  void warning(Diagnostic d);
  void append(const Diagnostics& other);

  bool hasErrors() const;
  const std::vector<Diagnostic>& all() const { return items_; }
  std::vector<Diagnostic> warnings() const;

  /// Throws InputError holding every error (and warning) if any error was recorded.
  void throwIfErrors() const;

 private:
  void add(Diagnostic d);
  std::vector<Diagnostic> items_;
  std::unordered_set<std::string> seen_;  ///< items_ as formatted, for finding repeats in constant time
  std::size_t omittedErrors_ = 0, omittedWarnings_ = 0;
};

/// Bad user input: a file that is missing, malformed, or holds values out of range. The CLI maps it to
/// exit status 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  /// A single error with no file context (e.g. a command-line option).
  InputError(std::string key, std::string message);

  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// A simulation that could not be completed (diverged, fell, failed to converge). Exit status 1.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An output that could not be written (disk full, file too large, folder removed, permissions
/// changed during the run): not the user's input, so exit status 1, and a run's status "io_error".
class IoError : public std::runtime_error {
 public:
  /// `path`: the file that could not be written; `reason`: the system's words (strerror).
  IoError(std::string path, std::string reason);
  const std::string& path() const { return path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string path_, reason_;
};

}  // namespace ridersim

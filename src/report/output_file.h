#pragma once
// An output file that never looks complete before it is: it is written under "<name>.part" and
// renamed to its final name only by commit(). A run that dies leaves ".part" files behind, which
// nobody mistakes for results.

#include <fstream>
#include <string>

namespace ridersim::report {

class OutputFile {
 public:
  /// Opens `<path>.part` for writing; throws IoError naming the path if it cannot.
  explicit OutputFile(std::string path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::ostream& stream() { return out_; }
  /// Flushes what has been written (still under the ".part" name). Throws IoError (and removes the
  /// partial file) if writing failed.
  void flush();
  /// Closes the file and renames it to its final name; throws IoError naming the file (and removes
  /// the partial file) if writing failed.
  void commit();

  const std::string& path() const { return path_; }
  std::string partPath() const { return path_ + ".part"; }
  bool committed() const { return committed_; }

 private:
  /// Throws IoError naming the file, with the reason, after removing the partial file.
  [[noreturn]] void fail();

  std::string path_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Writes `text` to `path` atomically (temporary name, then rename).
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace ridersim::report

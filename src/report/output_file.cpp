#include "report/output_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/diagnostics.h"

namespace ridersim::report {

namespace {

/// Why writing to `path` fails, in the system's words. A stream that failed keeps no errno (the failing
/// write may be long past, and errno overwritten since), so the same write is tried again, unbuffered:
/// one more byte appended.
std::string whyWritesFail(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) return std::strerror(errno);
  const char byte = 0;
  const ssize_t n = ::write(fd, &byte, 1);
  const int error = errno;
  ::close(fd);
  return n == 1 ? std::string("the write failed") : std::strerror(error);
}

}  // namespace

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  out_.open(partPath(), std::ios::out | std::ios::trunc | std::ios::binary);
  if (!out_) throw IoError(path_, std::strerror(errno));
}

OutputFile::~OutputFile() {
  if (!committed_ && out_.is_open()) out_.close();  // the ".part" file stays as a marker of failure
}

void OutputFile::flush() {
  out_.flush();
  if (!out_) fail();
}

void OutputFile::fail() {
  const std::string reason = whyWritesFail(partPath());
  out_.close();
  // The partial file is removed: it would only fill a full disk further, and it is no result.
  std::remove(partPath().c_str());
  throw IoError(path_, reason);
}

void OutputFile::commit() {
  out_.flush();
  if (!out_) fail();
  out_.close();
  if (out_.fail()) fail();
  if (std::rename(partPath().c_str(), path_.c_str()) != 0) throw IoError(path_, std::strerror(errno));
  committed_ = true;
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  OutputFile file(path);
  file.stream() << text;
  file.commit();
}

}  // namespace ridersim::report

#include "report/output_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/diagnostics.h"

namespace ridersim {

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  out_.open(partPath(), std::ios::out | std::ios::trunc | std::ios::binary);
  if (!out_)
    throw InputError("outputs", "cannot write '" + partPath() + "': " + std::strerror(errno) +
                                    " (is the output folder writable?)");
}

OutputFile::~OutputFile() {
  if (!committed_ && out_.is_open()) out_.close();  // the ".part" file stays as a marker of failure
}

void OutputFile::flush() { out_.flush(); }

void OutputFile::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok) throw SimulationError("writing '" + partPath() + "' failed (disk full?)");
  if (std::rename(partPath().c_str(), path_.c_str()) != 0)
    throw SimulationError("cannot rename '" + partPath() + "' to '" + path_ + "': " + std::strerror(errno));
  committed_ = true;
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  OutputFile file(path);
  file.stream() << text;
  file.commit();
}

}  // namespace ridersim

#include "report/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>

#include "core/diagnostics.h"

namespace ridersim::report {

namespace fs = std::filesystem;

namespace {

/// This process's command line, as ps shows it (arguments separated by spaces).
std::string commandLine() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!text.empty() && text.back() == '\0') text.pop_back();
  for (char& c : text)
    if (c == '\0') c = ' ';
  return text.empty() ? "ridersim" : text;
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &utc);
  return text;
}

std::string holderOf(int fd) {
  std::string text(512, '\0');
  const ssize_t n = pread(fd, text.data(), text.size(), 0);
  text.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
  return text.empty() ? "another ridersim process" : text;
}

}  // namespace

FolderLock::FolderLock(std::string folder, const std::string& key) : folder_(std::move(folder)) {
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec || !fs::is_directory(folder_))
    throw InputError(key, "cannot create the output folder '" + folder_ + "': " +
                              (ec ? ec.message() : std::string("a file of that name is in the way")));
  const std::string path = (fs::path(folder_) / kFileName).string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd_ < 0)
    throw InputError(key, "cannot write in the output folder '" + folder_ + "': " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const std::string holder = error == EWOULDBLOCK ? holderOf(fd_) : std::string(std::strerror(error));
    ::close(fd_);
    fd_ = -1;
    throw InputError(key, "the output folder '" + folder_ + "' is in use by " + holder +
                              "; wait for it to end or choose another folder");
  }
  // The holder's line, for the message of whoever tries next. A failed write here (a full disk) only
  // makes that message vaguer; the lock itself holds.
  const std::string line = "process " + std::to_string(::getpid()) + " (" + commandLine() + ", since " + utcNow() + ")\n";
  if (::ftruncate(fd_, 0) == 0) {
    [[maybe_unused]] const ssize_t written = ::pwrite(fd_, line.data(), line.size(), 0);
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the lock
}

}  // namespace ridersim::report

#include "report/video_encoder.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "report/child_process.h"

extern char** environ;

namespace ridersim::report {

namespace {

// Lines of ffmpeg's error output quoted in a ToolFailed message.
constexpr int kQuotedFfmpegLines = 4;

// ffmpeg reads a name with a colon as "protocol:resource" and one starting with '-' as an option:
// the file protocol with an absolute path is neither.
std::string ffmpegFileUrl(const std::string& path) {
  return "file:" + std::filesystem::absolute(path).string();
}

// The frames arrive as the renderer draws them (render/image.h: RGBA, rows from the top), so no copy
// is made; libx264 in yuv420p, the one H.264 profile every browser plays; the index ("moov") first so
// that a browser starts playing before the whole file has arrived.
std::vector<std::string> ffmpegArguments(const std::string& executable, int width, int height, int fps,
                                         const std::string& output) {
  return {executable, "-hide_banner", "-loglevel", "error", "-y",
          "-f", "rawvideo", "-pixel_format", "rgba", "-video_size", fmt::format("{}x{}", width, height),
          "-framerate", std::to_string(fps), "-i", "pipe:0",
          "-an", "-c:v", "libx264", "-pix_fmt", "yuv420p", "-movflags", "+faststart",
          "-f", "mp4", ffmpegFileUrl(output)};
}

// Messages name the film as the user will look for it, not by the staging folder it is written in.
std::string fileName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

// Sends all of `bytes`; false once the reader has gone. A socket, not a pipe, because MSG_NOSIGNAL
// turns a dead reader into EPIPE here instead of a SIGPIPE that would end the whole run.
bool sendAll(int socket, const std::uint8_t* bytes, std::size_t size) {
  while (size > 0) {
    const ssize_t sent = ::send(socket, bytes, size, MSG_NOSIGNAL);
    if (sent < 0 && errno == EINTR) continue;
    if (sent <= 0) return false;
    bytes += sent;
    size -= static_cast<std::size_t>(sent);
  }
  return true;
}

}  // namespace

VideoEncoder::VideoEncoder(std::string path, int width, int height, int fps, std::string executable)
    : path_(std::move(path)), executable_(std::move(executable)), errorLog_(path_ + ".log"), width_(width),
      height_(height) {
  int sockets[2];
  // Close-on-exec on both ends: another child started meanwhile (gnuplot) must not hold ffmpeg's
  // input open, or ffmpeg would never see its end.
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0)
    throw IoError(path_, std::string("cannot open a pipe to ffmpeg: ") + std::strerror(errno));
  SpawnActions files;
  posix_spawn_file_actions_adddup2(&files.actions, sockets[1], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&files.actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&files.actions, STDERR_FILENO, errorLog_.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  std::vector<std::string> arguments = ffmpegArguments(executable_, width, height, fps, path_ + ".part");
  std::vector<char*> argv;
  for (std::string& a : arguments) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int spawnError = posix_spawnp(&pid_, executable_.c_str(), &files.actions, nullptr, argv.data(), environ);
  ::close(sockets[1]);
  input_ = sockets[0];
  if (spawnError != 0) {
    pid_ = -1;
    removeTemporaries();
    result_ = {VideoResult::Status::ToolMissing,
               fmt::format("film '{}' skipped: {}: cannot run '{}' ({}); install ffmpeg (Debian: apt install ffmpeg) "
                           "to get films",
                           fileName(path_), spawnError == ENOENT ? "ffmpeg not found" : "ffmpeg cannot be started",
                           executable_, std::strerror(spawnError))};
  }
}

VideoEncoder::~VideoEncoder() {
  if (pid_ > 0) abort("abandoned");
  if (input_ >= 0) ::close(input_);
}

bool VideoEncoder::addFrame(const render::Image& frame) {
  if (!running()) return false;
  if (frame.width() != width_ || frame.height() != height_)
    throw InputError("video", fmt::format("a {}x{} frame for a {}x{} film", frame.width(), frame.height(), width_,
                                          height_));
  if (!sendAll(input_, frame.bytes().data(), frame.bytes().size())) {
    failed_ = true;
    return false;
  }
  ++result_.frames;
  return true;
}

int VideoEncoder::wait() {
  ::close(input_);  // the end of the film, for ffmpeg
  input_ = -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

VideoResult VideoEncoder::finish() {
  if (pid_ <= 0) return result_;  // never started: the result says why
  const int exitStatus = wait();
  if (exitStatus != 0)
    return failure(exitStatus < 0 ? std::string("ended by a signal") : fmt::format("exited with status {}", exitStatus));
  std::error_code ec;
  if (std::filesystem::file_size(path_ + ".part", ec) == 0 || ec) return failure("wrote no film");
  if (failed_) return failure("stopped reading frames");
  std::remove(errorLog_.c_str());
  if (std::rename((path_ + ".part").c_str(), path_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    removeTemporaries();
    throw IoError(path_, reason);
  }
  result_.status = VideoResult::Status::Written;
  return result_;
}

VideoResult VideoEncoder::abort(const std::string& reason) {
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    wait();
  }
  removeTemporaries();
  result_.status = VideoResult::Status::Aborted;
  result_.message = fmt::format("film '{}' not written: {}", fileName(path_), reason);
  return result_;
}

VideoResult VideoEncoder::failure(const std::string& what) {
  const std::string quoted = firstLines(errorLog_, kQuotedFfmpegLines);
  removeTemporaries();
  result_.status = VideoResult::Status::ToolFailed;
  result_.message = fmt::format("film '{}' failed: {} {}{}", fileName(path_), executable_, what,
                                quoted.empty() ? std::string() : ": " + quoted);
  return result_;
}

void VideoEncoder::removeTemporaries() const {
  std::remove((path_ + ".part").c_str());
  std::remove(errorLog_.c_str());
}

}  // namespace ridersim::report

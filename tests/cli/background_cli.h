#pragma once
// The ridersim executable run in the background, its stdout and stderr in a log file, for tests that
// act on a run while it runs: signal it in a given phase, start a second one beside it.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace ridersim::test {

class BackgroundCli {
 public:
  /// Starts `ridersim arguments...`; its output goes to `log`.
  BackgroundCli(const std::vector<std::string>& arguments, std::string log) : log_(std::move(log)) {
    pid_ = fork();
    if (pid_ == 0) {
      const int out = ::open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(out, STDOUT_FILENO);
      dup2(out, STDERR_FILENO);
      std::vector<char*> argv{const_cast<char*>(RIDERSIM_CLI)};
      for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(RIDERSIM_CLI, argv.data());
      _exit(127);
    }
  }
  ~BackgroundCli() {
    if (!ended_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  BackgroundCli(const BackgroundCli&) = delete;
  BackgroundCli& operator=(const BackgroundCli&) = delete;

  pid_t pid() const { return pid_; }

  std::string output() const {
    std::ifstream in(log_, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  /// Waits until the output holds `text` (a line the command prints as a phase starts). False after
  /// `timeout` or if the command ended first.
  bool waitFor(const std::string& text, std::chrono::seconds timeout = std::chrono::seconds(120)) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      if (output().find(text) != std::string::npos) return true;
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        ended_ = true;
        status_ = status;
        return output().find(text) != std::string::npos;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

  /// Sends `sig` and returns the seconds from then until the command ended, and its wait status.
  std::pair<int, double> signalAndWait(int sig) {
    kill(pid_, sig);
    const auto sent = std::chrono::steady_clock::now();
    const int status = wait();
    return {status, std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count()};
  }

  /// Waits for the command to end; returns its wait status.
  int wait() {
    if (!ended_) {
      waitpid(pid_, &status_, 0);
      ended_ = true;
    }
    return status_;
  }

 private:
  std::string log_;
  pid_t pid_ = -1;
  bool ended_ = false;
  int status_ = 0;
};

}  // namespace ridersim::test

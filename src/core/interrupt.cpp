#include "core/interrupt.h"

#include <csignal>
#include <unistd.h>

namespace ridersim {

namespace {

std::atomic<bool> flag{false};
std::atomic<int> signals{0};

extern "C" void onInterrupt(int) {
  // Only async-signal-safe calls here: atomics and _exit.
  if (signals.fetch_add(1) >= 1) _exit(kExitOnSecondSignal);
  flag.store(true);
}

}  // namespace

const std::atomic<bool>& installInterruptHandlers() {
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a blocking wait (a child, a pipe) returns EINTR and looks at the flag
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  return flag;
}

const std::atomic<bool>& interruptFlag() { return flag; }

}  // namespace ridersim

#pragma once
// Long C++ work called from Python: with the GIL released (other Python threads, and other runs, go
// on meanwhile) and stoppable by Ctrl-C.
//
// Python's own SIGINT handler stays in place (the command line's, core/interrupt.h, is never installed
// here): it only notes the signal, which Python code then sees at PyErr_CheckSignals(). So the work
// runs on a worker thread while the calling thread waits in short slices, checking for signals in
// between with the GIL held. A signal sets the interrupt flag the work's stages already poll; once the
// work has stopped (within a chunk of simulated time), the pending KeyboardInterrupt is raised.
// Signals reach Python's main thread only: a call from another thread cannot be interrupted.

#include <atomic>
#include <chrono>
#include <exception>
#include <future>
#include <optional>
#include <thread>

#include <pybind11/pybind11.h>

namespace ridersim::python {

/// How often the waiting thread looks for a signal; the work itself stops within its own chunk.
inline constexpr std::chrono::milliseconds kSignalPollInterval{50};

/// Calls `work(interrupt)` on a worker thread, the GIL released, and returns its result. Throws the
/// work's exception, or pybind11::error_already_set (KeyboardInterrupt) if a signal stopped it; the
/// result of interrupted work is discarded, after the work has returned.
template <class Work>
auto callInterruptibly(Work work) -> decltype(work(static_cast<const std::atomic<bool>*>(nullptr))) {
  std::atomic<bool> interrupt{false};
  auto result = std::async(std::launch::async, [&work, &interrupt] { return work(&interrupt); });
  bool signalled = false;
  while (true) {
    {
      pybind11::gil_scoped_release released;
      if (result.wait_for(kSignalPollInterval) == std::future_status::ready) break;
    }
    if (!signalled && PyErr_CheckSignals() != 0) {  // the handler raised (KeyboardInterrupt): stop the work
      signalled = true;
      interrupt.store(true);
    }
  }
  if (signalled) {
    try {
      result.get();  // the work's own outcome no longer matters; its exception neither
    } catch (...) {
    }
    throw pybind11::error_already_set();
  }
  return result.get();
}

}  // namespace ridersim::python

#pragma once
// Ctrl-C and SIGTERM for the whole program. The first signal asks every phase of the work under way
// (loading, simulating, drawing, writing) to stop at its next check, which each makes at least every
// few tenths of a second, and end with status "interrupted"; a second signal exits at once with status
// 130 (128 + SIGINT), for a user who will not wait even that long.
//
// The flag is passed down explicitly (`const std::atomic<bool>*` in each stage's options), so that the
// stages stay testable without signals; only the command line installs the handlers.

#include <atomic>

namespace ridersim {

/// Installs the handlers for SIGINT and SIGTERM (idempotent). Returns the flag they set.
const std::atomic<bool>& installInterruptHandlers();

/// The flag the handlers set (false until a first signal).
const std::atomic<bool>& interruptFlag();

/// True once `flag` (may be null: never) is set.
inline bool interrupted(const std::atomic<bool>* flag) { return flag && flag->load(std::memory_order_relaxed); }

/// The exit status of the second signal.
inline constexpr int kExitOnSecondSignal = 130;

}  // namespace ridersim

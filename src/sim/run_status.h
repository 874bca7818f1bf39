#pragma once
// How a run ended, and its name in summary.json and on the command line.

#include "core/named_enum.h"

namespace ridersim::sim {

enum class RunStatus {
  Complete,
  Fell,
  Diverged,
  IntegratorFailed,
  Interrupted,  ///< a signal stopped it, in whichever phase (simulating, drawing, writing)
  IoError,      ///< an output could not be written (the summary names the file)
};

}  // namespace ridersim::sim

namespace ridersim {

template <>
struct EnumNames<sim::RunStatus> {
  static constexpr std::array<std::pair<sim::RunStatus, std::string_view>, 6> table{{
      {sim::RunStatus::Complete, "complete"},
      {sim::RunStatus::Fell, "fell"},
      {sim::RunStatus::Diverged, "diverged"},
      {sim::RunStatus::IntegratorFailed, "integrator_failed"},
      {sim::RunStatus::Interrupted, "interrupted"},
      {sim::RunStatus::IoError, "io_error"},
  }};
};

}  // namespace ridersim


#pragma once
// How a run ended, and its name in summary.json and on the command line.

#include "core/named_enum.h"

namespace ridersim {

enum class RunStatus {
  Complete,
  Fell,
  Diverged,
  IntegratorFailed,
  Interrupted,  ///< a signal stopped it, in whichever phase (simulating, drawing, writing)
  IoError,      ///< an output could not be written (the summary names the file)
};

template <>
struct EnumNames<RunStatus> {
  static constexpr std::array<std::pair<RunStatus, std::string_view>, 6> table{{
      {RunStatus::Complete, "complete"},
      {RunStatus::Fell, "fell"},
      {RunStatus::Diverged, "diverged"},
      {RunStatus::IntegratorFailed, "integrator_failed"},
      {RunStatus::Interrupted, "interrupted"},
      {RunStatus::IoError, "io_error"},
  }};
};

}  // namespace ridersim

#include "cli/progress_printer.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace ridersim::cli {

void ProgressPrinter::finishLine() {
  if (lineOpen_) out_ << '\n' << std::flush;
  lineOpen_ = false;
}

void ProgressPrinter::phase(const char* name) {
  finishLine();
  out_ << "  " << name << '\n' << std::flush;
}

void ProgressPrinter::progress(const char* task, double done, double total) {
  if (!(total > 0)) return;
  if (task_ != task) {
    finishLine();
    task_ = task;
    shown_ = -1;
  }
  const int percent = static_cast<int>(std::floor(100 * std::clamp(done / total, 0.0, 1.0)));
  // A terminal is redrawn at each new per cent; a log gets 0, 10, ..., 100 %.
  const int step = terminal_ ? 1 : 10;
  if (percent / step == shown_ / step && shown_ >= 0) return;
  shown_ = percent;
  if (terminal_) {
    out_ << fmt::format("\r    {} {:3d} %", task, percent) << std::flush;
    lineOpen_ = percent < 100;
    if (!lineOpen_) out_ << '\n' << std::flush;
  } else {
    out_ << fmt::format("    {} {:3d} %\n", task, percent / step * step) << std::flush;
  }
}

}  // namespace ridersim::cli

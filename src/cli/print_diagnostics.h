#pragma once
#include <iostream>
#include <vector>

#include "core/diagnostics.h"

namespace ridersim::cli {

/// Prints warnings to stderr, one per line.
inline void printWarnings(const std::vector<Diagnostic>& warnings) {
  for (const Diagnostic& w : warnings) std::cerr << w.format() << '\n';
}

}  // namespace ridersim::cli

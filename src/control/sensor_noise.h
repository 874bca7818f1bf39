#pragma once
// Reproducible sensor noise: the value for (seed, sample, channel) is a fixed function of those three
// numbers, so a run gives the same noise however often Simbody re-evaluates a sample, and two runs of
// the same scenario are identical.

#include <cstdint>

namespace ridersim::control {

/// A standard normal deviate from (seed, sample index, channel), by splitmix64 hashing and Box-Muller.
double gaussianNoise(std::uint64_t seed, std::uint64_t sample, std::uint64_t channel);

}  // namespace ridersim::control

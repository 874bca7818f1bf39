#include "control/sensor_noise.h"

#include <cmath>

namespace ridersim::control {

namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// Uniform in (0, 1): 53 random bits, never exactly 0.
double uniform(std::uint64_t bits) { return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53; }

}  // namespace

double gaussianNoise(std::uint64_t seed, std::uint64_t sample, std::uint64_t channel) {
  const std::uint64_t key = splitmix64(splitmix64(seed) ^ splitmix64(sample * 4 + channel));
  const double u1 = uniform(splitmix64(key)), u2 = uniform(splitmix64(key + 1));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

}  // namespace ridersim::control

#pragma once
// A fixed-length delay line of samples taken at a constant period: push() stores the newest,
// lagged(n) returns the one pushed n pushes ago (0: the newest). Before n pushes have happened it
// returns the oldest it holds, which a caller fills at the start with the sample of the initial state
// (fill()), as a sensor reading the same value since before the start would. Held by value in a
// Simbody State (a discrete variable), so it is copyable and allocates only when built.

#include <cassert>
#include <vector>

namespace ridersim::driver {

template <class T>
class DelayLine {
 public:
  /// Holds the newest `maxLag` + 1 samples.
  explicit DelayLine(int maxLag = 0, const T& initial = T()) : samples_(maxLag + 1, initial) {}

  void fill(const T& sample) { samples_.assign(samples_.size(), sample); }
  void push(const T& sample) {
    newest_ = (newest_ + 1) % static_cast<int>(samples_.size());
    samples_[newest_] = sample;
  }
  /// The sample pushed `lag` pushes ago, 0 <= lag <= maxLag().
  const T& lagged(int lag) const {
    assert(lag >= 0 && lag <= maxLag());
    const int n = static_cast<int>(samples_.size());
    return samples_[(newest_ - lag + n) % n];
  }
  int maxLag() const { return static_cast<int>(samples_.size()) - 1; }

 private:
  std::vector<T> samples_;
  int newest_ = 0;
};

}  // namespace ridersim::driver

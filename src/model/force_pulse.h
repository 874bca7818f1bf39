#pragma once
// ForcePulse: the time course of a push or a gust (model/disturbance_spec.h), a smoothed rectangle.
//
// The force rises from zero to `magnitude` over `rise` seconds as a raised cosine (1 - cos)/2, holds
// for `hold` seconds and falls back the same way over `fall` seconds. Why this shape:
//  - Its force and its rate are continuous (the cosine edges start and end with zero slope), so an
//    adaptive integrator (rkm) passes the edges without a chain of rejected steps, and a fixed step
//    integrates its impulse to O(h^2). A plain rectangle jumps: a fixed 1 ms step then delivers its
//    edges a step early or late, up to F·h = 0.1 N·s of a 100 N push (0.5 % of its 20 N·s) per edge.
//  - A half-sine was the other candidate: its peak is pi/2 times its mean, so "100 N for 0.2 s" would
//    either peak at 157 N or carry 2/pi of the impulse. The smoothed rectangle keeps both at what the
//    scenario says: it holds `magnitude`, and each edge's area is magnitude·edge/2, so the impulse is
//    magnitude·(hold + (rise + fall)/2) exactly.
// A push given as "F for T s with edges e" is the pulse with rise = fall = e and hold = T - e: its
// width at half force is T and its impulse F·T (disturbance_spec.h).

#include <cmath>

#include "core/units.h"

namespace ridersim::model {

struct ForcePulse {
  double start = 0;      ///< the force begins to rise [s]
  double rise = 0.02;    ///< [s], > 0
  double hold = 0;       ///< at full force [s], >= 0
  double fall = 0.02;    ///< [s], > 0
  double magnitude = 0;  ///< [N]

  double end() const { return start + rise + hold + fall; }  ///< back to zero [s]
  /// The integral of the force over time [N·s].
  double impulse() const { return magnitude * (hold + 0.5 * (rise + fall)); }
  /// The force at time t [N].
  double value(double t) const {
    const double u = t - start;
    if (u <= 0 || u >= rise + hold + fall) return 0;
    if (u < rise) return magnitude * edge(u / rise);
    if (u <= rise + hold) return magnitude;
    return magnitude * edge((rise + hold + fall - u) / fall);
  }

 private:
  /// The raised-cosine edge from 0 (x = 0) to 1 (x = 1), zero slope at both ends.
  static double edge(double x) { return 0.5 * (1 - std::cos(units::kPi * x)); }
};

}  // namespace ridersim::model

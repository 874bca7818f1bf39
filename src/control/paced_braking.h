#pragma once
// A braking paced by the inverted pendulum: how the product controller follows the corners of an
// external speed profile where its braking begins and ends (`controller.product.braking_pace_per_s`).
//
// Why. To brake at a the whole centre of mass must stand a·H/g behind the wheels' contact (H its
// height), and at constant speed it stands over it. The distance d = x_axle − x_com can only grow by
// the axle running ahead of the COM: v_axle = v_com + ḋ, exactly, whatever leans (the chassis or the
// rider). The COM only slows once braking, so the vehicle's speed does not rise above its speed at
// the onset only if ḋ = (H/g)·ȧ ≤ v₀ − v_com, the speed lost so far. A jerk-limited onset (ȧ = J)
// breaks that at its first instant by (H/g)·J: 0.30 m/s for scenario H at 3 m/s³ (measured 0.36).
// An exponential onset a ∝ e^{ωt} has (H/g)·ȧ = (H/g)·ω²·(speed lost), which never exceeds the speed
// lost while ω ≤ √(g/H): no surge. Ending a stop is the same in reverse (the axle must fall behind the
// COM as the deceleration eases): an exponential release a ∝ e^{−ωt} ends it without a roll-back.
//
// What. At each corner where the profile's braking (the part of its acceleration that slows the
// vehicle toward rest) changes by Δb, the S-curve's centred window (profile_s_curve.h) is replaced by
// a mean-zero exponential spread of Δb: an onset rises as e^{ω(t − t_k − c)} until t_k + c, a release
// starts c before its corner and decays as e^{−ω(t − t_k + c)}, c ≈ 1/ω. Both have unit area and mean
// zero, so the followed speed is the profile's own after each transient, and each leaves the same
// position offset (≈ Δb/(2ω²)) that an onset and its release cancel: a braking to rest ends on the
// profile's speed and position. Each exponential is cut where it falls to 10⁻³ of Δb (lowered by that
// and rescaled, so the acceleration stays continuous), so a release ends in finite time
// (ln 1000/ω − c ≈ 3 s after its corner at ω = 2) and the reference is then exactly at rest, as any
// other profile's is. Every other corner keeps the S-curve. Linear in the profile, so the
// result is the S-curve plus, per braking corner, Δb·(exponential − window) in speed, position and
// acceleration.

#include <vector>

#include "control/speed_setpoint.h"

namespace ridersim::control {

class PacedBraking {
 public:
  /// The braking corners of `profile`, each spread at `rate` ω [1/s] instead of the S-curve's
  /// window `window` T [s] (0: the profile as written); rate 0: no corner changed.
  PacedBraking(const ReferenceProfile& profile, double rate, double window);

  /// What to add to the S-curve's reference at time t [s].
  SpeedReference correction(double t) const;
  /// How many corners are paced (for tests).
  std::size_t corners() const { return corners_.size(); }

 private:
  struct Corner {
    double t = 0;        ///< the profile's corner [s]
    double change = 0;   ///< Δb, the change of its braking part [m/s²]
    bool onset = false;  ///< the braking grows here (else it eases)
  };
  std::vector<Corner> corners_;
  double rate_ = 0, window_ = 0;
};

}  // namespace ridersim::control

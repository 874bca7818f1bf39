#pragma once
// MobilizerReactions: the reaction force at every mobilizer of a matter subsystem (Simbody's
// SimbodyMatterSubsystem::calcMobilizerReactionForces), as a Measure whose value is computed once
// per realization to Stage::Acceleration. Several readers of one sample ask for it — the load cells
// of the safety detector and of the rider detection, the watch on the feet, the recorder's joint
// loads — and each request used to repeat the whole outward-and-inward sweep over the tree.
//
// Value: one SpatialVec (moment, force) per MobilizedBodyIndex, in Ground axes, the force the
// parent's mobilizer exerts on the body at the body's mobilizer frame origin M, as Simbody returns it.
// Ground's entry is zero.

#include "core/simbody.h"

namespace ridersim {

class MobilizerReactions : public SimTK::Measure_<SimTK::Vector_<SimTK::SpatialVec>> {
 public:
  using Reactions = SimTK::Vector_<SimTK::SpatialVec>;

  MobilizerReactions() = default;  ///< an empty handle
  /// Adds the measure to `subsystem` (before its topology is realized); it reads `matter`'s reactions.
  MobilizerReactions(SimTK::Subsystem& subsystem, const SimTK::SimbodyMatterSubsystem& matter);

  /// The reactions of `state` (Stage::Acceleration), computed on the first request after the state
  /// last changed.
  const Reactions& of(const SimTK::State& state) const { return getValue(state); }
};

}  // namespace ridersim

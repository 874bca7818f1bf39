#pragma once
// StateCache<T>: a value a force element derives from the state (a deflection, a contact geometry),
// kept in a lazy cache entry of its subsystem so that the element's calcForce and its readers in the
// event handlers compute it once until the state changes at or before the stage it depends on.
// Allocate it in the element's realizeTopology(), as ForceMemory.

#include "core/simbody.h"

namespace ridersim {

template <class T>
class StateCache {
 public:
  /// `dependsOn`: the earliest stage whose change invalidates the value (Velocity for a quantity of
  /// positions and speeds).
  StateCache(const SimTK::Subsystem& subsystem, SimTK::Stage dependsOn) : subsystem_(subsystem), dependsOn_(dependsOn) {}

  void allocate(SimTK::State& state) const {
    index_ = subsystem_.allocateLazyCacheEntry(state, dependsOn_, new SimTK::Value<T>(T()));
  }

  /// The cached value, computed by `compute(T&)` first if the state changed since it last was.
  template <class Compute>
  const T& get(const SimTK::State& state, Compute&& compute) const {
    if (!subsystem_.isCacheValueRealized(state, index_)) {
      compute(SimTK::Value<T>::updDowncast(subsystem_.updCacheEntry(state, index_)).upd());
      subsystem_.markCacheValueRealized(state, index_);
    }
    return SimTK::Value<T>::downcast(subsystem_.getCacheEntry(state, index_)).get();
  }

 private:
  const SimTK::Subsystem& subsystem_;
  SimTK::Stage dependsOn_;
  mutable SimTK::CacheEntryIndex index_;
};

}  // namespace ridersim

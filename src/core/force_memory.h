#pragma once
// ForceMemory<T>: what a force element remembers between event handlers (rest offsets, a release, a
// phase), kept in the Simbody State as one discrete variable holding a T, so that it is part of the
// simulated system. Only handlers change it, and a change alters forces, not positions: it
// invalidates Stage::Dynamics. Allocate it in the element's realizeTopology().

#include "core/simbody.h"

namespace ridersim {

template <class T>
class ForceMemory {
 public:
  explicit ForceMemory(const SimTK::Subsystem& subsystem) : subsystem_(subsystem) {}

  void allocate(SimTK::State& state) const {
    index_ = state.allocateDiscreteVariable(subsystem_.getMySubsystemIndex(), SimTK::Stage::Dynamics,
                                            new SimTK::Value<T>(T()));
  }
  const T& get(const SimTK::State& state) const {
    return SimTK::Value<T>::downcast(state.getDiscreteVariable(subsystem_.getMySubsystemIndex(), index_)).get();
  }
  T& upd(SimTK::State& state) const {
    return SimTK::Value<T>::updDowncast(state.updDiscreteVariable(subsystem_.getMySubsystemIndex(), index_)).upd();
  }

 private:
  const SimTK::Subsystem& subsystem_;
  mutable SimTK::DiscreteVariableIndex index_;
};

}  // namespace ridersim

#include "core/mobilizer_reactions.h"

namespace ridersim {

namespace {

using Base = SimTK::Measure_<MobilizerReactions::Reactions>;

class ReactionsImplementation : public Base::Implementation {
 public:
  explicit ReactionsImplementation(const SimTK::SimbodyMatterSubsystem& matter) : matter_(matter) {}

  Implementation* cloneVirtual() const override { return new ReactionsImplementation(*this); }
  /// The reactions need the accelerations; a lazy entry at that stage is invalidated with them.
  SimTK::Stage getDependsOnStageVirtual(int) const override { return SimTK::Stage::Acceleration; }
  void calcCachedValueVirtual(const SimTK::State& state, int, MobilizerReactions::Reactions& value) const override {
    matter_.calcMobilizerReactionForces(state, value);
  }

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
};

}  // namespace

MobilizerReactions::MobilizerReactions(SimTK::Subsystem& subsystem, const SimTK::SimbodyMatterSubsystem& matter)
    : Base(subsystem, new ReactionsImplementation(matter), AbstractMeasure::SetHandle()) {}

}  // namespace ridersim

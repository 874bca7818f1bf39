#include "vehicle/gear_coupling.h"

namespace ridersim::vehicle {

namespace {

using SimTK::ConstrainedMobilizerIndex;
using SimTK::ConstrainedUIndex;
using SimTK::MobilizerUIndex;

class GearImplementation : public SimTK::Constraint::Custom::Implementation {
 public:
  GearImplementation(SimTK::SimbodyMatterSubsystem& matter, const SimTK::MobilizedBody& rotor,
                     const SimTK::MobilizedBody& wheel, double ratio)
      : Implementation(matter, 0, 1, 0), ratio_(ratio) {
    rotor_ = addConstrainedMobilizer(rotor);
    wheel_ = addConstrainedMobilizer(wheel);
  }
  Implementation* clone() const override { return new GearImplementation(*this); }

  void calcVelocityErrors(const SimTK::State& s, const SimTK::Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
                          const SimTK::Array_<SimTK::Real, ConstrainedUIndex>& u,
                          SimTK::Array_<SimTK::Real>& verr) const override {
    verr[0] = getOneU(s, u, rotor_, MobilizerUIndex(0)) - ratio_ * getOneU(s, u, wheel_, MobilizerUIndex(0));
  }

  void calcVelocityDotErrors(const SimTK::State& s, const SimTK::Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
                             const SimTK::Array_<SimTK::Real, ConstrainedUIndex>& udot,
                             SimTK::Array_<SimTK::Real>& vaerr) const override {
    vaerr[0] = getOneUDot(s, udot, rotor_, MobilizerUIndex(0)) - ratio_ * getOneUDot(s, udot, wheel_, MobilizerUIndex(0));
  }

  void addInVelocityConstraintForces(const SimTK::State& s, const SimTK::Array_<SimTK::Real>& multipliers,
                                     SimTK::Array_<SimTK::SpatialVec, SimTK::ConstrainedBodyIndex>&,
                                     SimTK::Array_<SimTK::Real, ConstrainedUIndex>& mobilityForces) const override {
    const SimTK::Real lambda = multipliers[0];
    addInOneMobilityForce(s, rotor_, MobilizerUIndex(0), lambda, mobilityForces);
    addInOneMobilityForce(s, wheel_, MobilizerUIndex(0), -ratio_ * lambda, mobilityForces);
  }

 private:
  double ratio_;
  ConstrainedMobilizerIndex rotor_, wheel_;
};

}  // namespace

GearCoupling::GearCoupling(SimTK::SimbodyMatterSubsystem& matter, const SimTK::MobilizedBody& rotor,
                           const SimTK::MobilizedBody& wheel, double ratio)
    : SimTK::Constraint::Custom(new GearImplementation(matter, rotor, wheel, ratio)) {}

}  // namespace ridersim::vehicle

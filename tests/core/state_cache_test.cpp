// The two per-state caches: MobilizerReactions (a Measure at Stage::Acceleration) and StateCache (a
// force element's lazy entry). Each must give what a fresh computation gives, compute once per
// state, and compute again as soon as the state changes at or before the stage it depends on: a
// stale value would silently feed one sample's loads into the next.

#include <gtest/gtest.h>

#include "core/mobilizer_reactions.h"
#include "core/state_cache.h"

namespace ridersim {
namespace {

/// A 1 kg point mass on a massless 1 m rod, pinned at the origin, under gravity.
struct Pendulum {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::Force::UniformGravity gravity{forces, matter, SimTK::Vec3(0, -9.81, 0)};
  SimTK::MobilizedBody::Pin rod{matter.Ground(), SimTK::Transform(),
                                SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(0))),
                                SimTK::Transform(SimTK::Vec3(0, 1, 0))};
};

TEST(MobilizerReactions, EqualSimbodysOwnAndFollowTheStateFromOneSampleToTheNext) {
  Pendulum p;
  const MobilizerReactions reactions(p.forces, p.matter);
  SimTK::State state = p.system.realizeTopology();
  p.rod.setOneQ(state, 0, 0.3);
  p.system.realize(state, SimTK::Stage::Acceleration);
  SimTK::Vector_<SimTK::SpatialVec> direct;
  p.matter.calcMobilizerReactionForces(state, direct);
  const SimTK::Vec3 atRest = reactions.of(state)[p.rod.getMobilizedBodyIndex()][1];
  EXPECT_EQ(atRest, direct[p.rod.getMobilizedBodyIndex()][1]);

  // Swinging at 2 rad/s the pin pulls the mass m·ω²·L = 4 N harder toward itself (by hand: the
  // centripetal force; the angular acceleration, from gravity alone, is unchanged).
  p.rod.setOneU(state, 0, 2);
  p.system.realize(state, SimTK::Stage::Acceleration);
  const SimTK::Vec3 swinging = reactions.of(state)[p.rod.getMobilizedBodyIndex()][1];
  p.matter.calcMobilizerReactionForces(state, direct);
  EXPECT_EQ(swinging, direct[p.rod.getMobilizedBodyIndex()][1]);
  const SimTK::Vec3 towardPin = p.rod.getBodyRotation(state) * SimTK::Vec3(0, 1, 0);
  EXPECT_NEAR(~(swinging - atRest) * towardPin, 4.0, 1e-9);
}

/// A force element that applies nothing and counts how often its cached value is computed.
class CountingElement : public SimTK::Force::Custom::Implementation {
 public:
  CountingElement(const SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& body)
      : body_(body), speed_(forces, SimTK::Stage::Velocity) {}
  void realizeTopology(SimTK::State& state) const override { speed_.allocate(state); }
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector&) const override {
    speed(state);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  /// The mass's speed [m/s] (Stage::Velocity).
  double speed(const SimTK::State& state) const {
    return speed_.get(state, [&](double& v) {
      ++computed;
      v = body_.findStationVelocityInGround(state, SimTK::Vec3(0)).norm();
    });
  }
  mutable int computed = 0;

 private:
  const SimTK::MobilizedBody& body_;
  StateCache<double> speed_;
};

TEST(StateCache, ComputesOncePerStateAndAgainWhenItsStageChanges) {
  Pendulum p;
  auto* element = new CountingElement(p.forces, p.rod);
  SimTK::Force::Custom(p.forces, element);
  // A Dynamics-stage discrete variable, as the controller's memory: changing it must not throw the
  // kinematic value away.
  const SimTK::Measure_<double>::Variable command(p.forces, SimTK::Stage::Dynamics, 0);
  SimTK::State state = p.system.realizeTopology();
  p.rod.setOneU(state, 0, 2);
  p.system.realize(state, SimTK::Stage::Acceleration);  // calcForce computes it
  EXPECT_EQ(element->computed, 1);
  EXPECT_DOUBLE_EQ(element->speed(state), 2.0);  // ω·L
  EXPECT_EQ(element->computed, 1);

  command.setValue(state, 1);
  p.system.realize(state, SimTK::Stage::Acceleration);
  EXPECT_DOUBLE_EQ(element->speed(state), 2.0);
  EXPECT_EQ(element->computed, 1);

  p.rod.setOneU(state, 0, 3);
  EXPECT_LT(state.getSystemStage(), SimTK::Stage::Velocity);
  p.system.realize(state, SimTK::Stage::Velocity);
  EXPECT_DOUBLE_EQ(element->speed(state), 3.0);
  EXPECT_EQ(element->computed, 2);
}

}  // namespace
}  // namespace ridersim

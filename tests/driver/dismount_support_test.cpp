// DismountSupport on two free bodies and nothing else: a "pelvis" (mass m) and a "platform" (mass M),
// no gravity, so that every acceleration is the element's force over a mass, worked out by hand from
// driver/dismount_support.h: off, it does nothing; on the platform, a spring-damper holds the pelvis
// to the platform and the platform takes the reaction; on the ground, the anchor moves back and down
// along the smooth step while the ground carries the rider's weight at its COM, and the platform
// feels nothing.

#include <gtest/gtest.h>

#include "core/simbody.h"
#include "driver/dismount_support.h"

namespace ridersim::driver {
namespace {

constexpr double kPelvisMass = 50, kPlatformMass = 20, kWeight = 700;  // [kg, kg, N]
constexpr double kPelvisIzz = 2.0;                                      // [kg·m²]
constexpr double kPlatformHeight = 0.3;                                 // the stance frame above the ground [m]
const SimTK::Vec3 kComOnPelvis(0.1, 0, 0);  // the rider's COM, a pelvis station (the weight's lever)

struct TwoBodies {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::MobilizedBody::Free pelvis, platform;
  StepOffSpec spec;
  const DismountSupport* support = nullptr;  // owned by the force element
  SimTK::State state;

  TwoBodies() {
    pelvis = SimTK::MobilizedBody::Free(
        matter.Ground(), SimTK::Body::Rigid(SimTK::MassProperties(kPelvisMass, SimTK::Vec3(0),
                                                                  SimTK::Inertia(1.0, 1.0, kPelvisIzz))));
    platform = SimTK::MobilizedBody::Free(
        matter.Ground(), SimTK::Body::Rigid(SimTK::MassProperties(kPlatformMass, SimTK::Vec3(0),
                                                                  SimTK::Inertia(1.0))));
    const SimTK::MobilizedBody p = pelvis;
    auto* impl = new DismountSupport(
        matter, forces, pelvis.getMobilizedBodyIndex(), platform.getMobilizedBodyIndex(), SimTK::Transform(),
        [p](const SimTK::State& s) { return p.findStationLocationInGround(s, kComOnPelvis); }, kWeight, spec);
    support = impl;
    SimTK::Force::Custom(forces, impl);
    system.realizeTopology();
    state = system.getDefaultState();
    platform.setQToFitTranslation(state, SimTK::Vec3(0, kPlatformHeight, 0));
    pelvis.setQToFitTranslation(state, SimTK::Vec3(0, 1.2, 0));
    system.realize(state, SimTK::Stage::Velocity);
  }
  void realize() { system.realize(state, SimTK::Stage::Acceleration); }
  SimTK::Vec3 pelvisAcceleration() const { return pelvis.getBodyOriginAcceleration(state); }
  SimTK::Vec3 platformAcceleration() const { return platform.getBodyOriginAcceleration(state); }
};

void expectNear(const SimTK::Vec3& a, const SimTK::Vec3& b, double tol) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tol) << "component " << i;
}

// Guards the Off phase: before the rider leaves, the element must not touch the model.
TEST(DismountSupport, OffAppliesNothing) {
  TwoBodies b;
  EXPECT_EQ(b.support->phase(b.state), DismountSupport::Phase::Off);
  b.pelvis.setUToFitLinearVelocity(b.state, SimTK::Vec3(0.3, 0, 0));
  b.realize();
  expectNear(b.pelvisAcceleration(), SimTK::Vec3(0), 1e-12);
  expectNear(b.platformAcceleration(), SimTK::Vec3(0), 1e-12);
}

// Guards the OnPlatform spring and its reaction: the pelvis raised 1 cm from its held pose is pulled
// back with k·0.01 = 200 N, and the platform takes the same force upward; a platform that carries the
// pelvis along (both moved alike) makes no force; a platform moving under a still pelvis drags it by c·v.
TEST(DismountSupport, OnThePlatformHoldsThePelvisToItAndLoadsThePlatform) {
  TwoBodies b;
  b.support->holdOnPlatform(b.state);
  EXPECT_EQ(b.support->phase(b.state), DismountSupport::Phase::OnPlatform);
  b.pelvis.setQToFitTranslation(b.state, SimTK::Vec3(0, 1.21, 0));
  b.realize();
  const double force = b.spec.stiffness * 0.01;
  expectNear(b.pelvisAcceleration(), SimTK::Vec3(0, -force / kPelvisMass, 0), 1e-9);
  expectNear(b.platformAcceleration(), SimTK::Vec3(0, force / kPlatformMass, 0), 1e-9);

  b.platform.setQToFitTranslation(b.state, SimTK::Vec3(0.4, kPlatformHeight + 0.01, 0));
  b.pelvis.setQToFitTranslation(b.state, SimTK::Vec3(0.4, 1.21, 0));
  b.realize();
  expectNear(b.pelvisAcceleration(), SimTK::Vec3(0), 1e-9);

  b.platform.setUToFitLinearVelocity(b.state, SimTK::Vec3(0.2, 0, 0));
  b.realize();
  expectNear(b.pelvisAcceleration(), SimTK::Vec3(b.spec.damping * 0.2 / kPelvisMass, 0, 0), 1e-9);
}

// Guards the OnGround anchor's path and the carried weight: stepping down at t = 0 from a platform
// 0.3 m high (stance x forward), the anchor ends 0.5 m back (-x) and 0.3 m down after the step's
// 0.6 s; half-way it is half-way (s = 1/2) moving at s'·path with s' = 6·x(1-x)/T = 2.5 /s. The
// weight acts up at the COM (a lever of 0.1 m: a spin about +z), and nothing acts on the platform.
TEST(DismountSupport, OnTheGroundTheAnchorStepsBackAndDownAndTheGroundCarriesTheWeight) {
  TwoBodies b;
  b.support->stepDown(b.state);
  EXPECT_EQ(b.support->phase(b.state), DismountSupport::Phase::OnGround);
  const SimTK::Vec3 path(-b.spec.stepBack, -kPlatformHeight, 0);
  const SimTK::Vec3 weight(0, kWeight, 0);

  b.state.setTime(b.spec.stepDuration);
  b.realize();
  expectNear(b.pelvisAcceleration(), (b.spec.stiffness * path + weight) / kPelvisMass, 1e-9);
  EXPECT_NEAR(b.pelvis.getBodyAngularAcceleration(b.state)[2], 0.1 * kWeight / kPelvisIzz, 1e-9);
  expectNear(b.platformAcceleration(), SimTK::Vec3(0), 1e-12);

  b.state.setTime(0.5 * b.spec.stepDuration);
  b.realize();
  const SimTK::Vec3 half = b.spec.stiffness * 0.5 * path + b.spec.damping * (1.5 / b.spec.stepDuration) * path;
  expectNear(b.pelvisAcceleration(), (half + weight) / kPelvisMass, 1e-9);
}

}  // namespace
}  // namespace ridersim::driver

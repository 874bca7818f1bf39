// TireForce on one wheel body and flat ground, nothing else (as Simbody's own tests put one body on a
// half-space): a free wheel of mass m, its spin axis the body's z, gravity g. Each case sets the
// wheel's pose and velocity, and checks the contact the element reports and the acceleration of the
// body it produces against the law (tire_law.h) worked out by hand.

#include <gtest/gtest.h>

#include <cmath>

#include "core/simbody.h"
#include "vehicle/tire_force.h"

namespace ridersim {
namespace {

constexpr double kWheelMass = 10, kWheelRadius = 0.2, kSpinInertia = 0.2, kG = 9.81;  // [kg, m, kg·m², m/s²]
constexpr double kTireStiffness = 1e5;  // k_z with theta = 1 (a linear spring: d = F_z/k_z) [N/m]

vehicle::TireSpec testTireSpec() {
  vehicle::TireSpec t;
  t.verticalStiffness = kTireStiffness;
  t.verticalExponent = 1;
  t.verticalDamping = 100;
  t.corneringCoefficient = 1000;
  t.muStatic = 0.9;
  t.muDynamic = 0.7;
  t.vMuStatic = 0.05;
  t.vMuDynamic = 0.2;
  t.rollingResistance = 0.015;
  t.standstillSpeed = 0.01;
  t.rollingStandstillSpeed = 0.01;
  return t;
}

/// One free wheel above flat ground, with its tire.
struct WheelOnGround {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::MobilizedBody::Free wheel;
  vehicle::TireForce tire;
  SimTK::State state;

  WheelOnGround() {
    SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, kG);
    const SimTK::Body::Rigid body(
        SimTK::MassProperties(kWheelMass, SimTK::Vec3(0), SimTK::Inertia(0.1, 0.1, kSpinInertia)));
    wheel = SimTK::MobilizedBody::Free(matter.Ground(), body);
    tire = vehicle::TireForce(forces, wheel, vehicle::TireLaw(testTireSpec(), kWheelRadius));
    system.realizeTopology();
    state = system.getDefaultState();
  }

  /// The wheel upright with its centre `deflection` below one radius, moving forward at `speed` and
  /// spinning about its axis at `spin` (forward rolling: negative), realized to Acceleration.
  void set(double deflection, double speed, double spin) {
    wheel.setQToFitTranslation(state, SimTK::Vec3(0, kWheelRadius - deflection, 0));
    wheel.setUToFitLinearVelocity(state, SimTK::Vec3(speed, 0, 0));
    wheel.setUToFitAngularVelocity(state, SimTK::Vec3(0, 0, spin));
    system.realize(state, SimTK::Stage::Acceleration);
  }
  SimTK::Vec3 acceleration() const { return wheel.getBodyOriginAcceleration(state); }
  double spinAcceleration() const { return wheel.getBodyAngularAcceleration(state)[2]; }
};

// Guards the vertical load and its direction: at the static deflection the tire carries the weight
// (the body hangs still); at twice that it pushes with twice the weight (net +g upward).
TEST(TireForce, CarriesTheWeightAtItsStaticDeflection) {
  WheelOnGround w;
  const double weight = kWheelMass * kG, d = weight / kTireStiffness;  // 0.981 mm
  w.set(d, 0, 0);
  const vehicle::TireContact c = w.tire.contact(w.state);
  ASSERT_TRUE(c.touching);
  EXPECT_NEAR(c.deflection, d, 1e-12);
  EXPECT_NEAR(c.normalForce, weight, 1e-9);
  EXPECT_NEAR(w.tire.load(w.state), weight, 1e-9);
  EXPECT_NEAR(c.point[1], 0, 1e-12);  // Q on the ground, under the centre
  EXPECT_NEAR(w.acceleration()[1], 0, 1e-9);
  w.set(2 * d, 0, 0);
  EXPECT_NEAR(w.acceleration()[1], kG, 1e-9);
  w.set(-0.01, 0, 0);  // a centimetre above: no contact, free fall
  EXPECT_FALSE(w.tire.contact(w.state).touching);
  EXPECT_NEAR(w.acceleration()[1], -kG, 1e-12);
}

// Guards the friction's sign and size (eq. 1): F_x = -mu(v_sx)·F_z opposes the contact point's slip.
// Sliding forward without spin (v_sx = +1 m/s, past v_mud) it brakes at mu_d·g; spinning forward in
// place (the contact point moves back at 1 m/s) it pushes forward at mu_d·g.
TEST(TireForce, FrictionOpposesTheSlipAtMuDynamicTimesTheLoad) {
  WheelOnGround w;
  const double weight = kWheelMass * kG, d = weight / kTireStiffness;
  w.set(d, 1.0, 0);
  vehicle::TireContact c = w.tire.contact(w.state);
  EXPECT_NEAR(c.slipSpeed, 1.0, 1e-12);
  EXPECT_NEAR(c.longitudinalForce, -0.7 * weight, 1e-9);
  EXPECT_NEAR(w.acceleration()[0], -0.7 * kG, 1e-9);
  w.set(d, 0, -1.0 / (kWheelRadius - d));
  c = w.tire.contact(w.state);
  EXPECT_NEAR(c.slipSpeed, -1.0, 1e-12);
  EXPECT_NEAR(c.longitudinalForce, 0.7 * weight, 1e-9);
  EXPECT_NEAR(w.acceleration()[0], 0.7 * kG, 1e-9);
}

// Guards the rolling resistance (eq. 7): rolling without slip at 2 m/s on the loaded radius R - d, no
// friction force, and the moment f_v·F_z·R (faded by w/sqrt(w² + v0²), w = Omega·R) slows the spin:
// the spin's angular acceleration is +M/I (rolling forward is a spin about -z).
TEST(TireForce, RollingWithoutSlipFeelsOnlyTheRollingResistanceMoment) {
  WheelOnGround w;
  const double weight = kWheelMass * kG, d = weight / kTireStiffness, v = 2.0;
  const double omega = v / (kWheelRadius - d);
  w.set(d, v, -omega);
  const vehicle::TireContact c = w.tire.contact(w.state);
  EXPECT_NEAR(c.slipSpeed, 0, 1e-12);
  EXPECT_NEAR(c.longitudinalForce, 0, 1e-9);
  const double rolling = omega * kWheelRadius;
  const double moment = 0.015 * weight * kWheelRadius * rolling / std::sqrt(rolling * rolling + 0.01 * 0.01);
  EXPECT_NEAR(c.rollingMoment, moment, 1e-12);
  EXPECT_NEAR(w.spinAcceleration(), moment / kSpinInertia, 1e-9);
  EXPECT_NEAR(w.acceleration()[0], 0, 1e-9);
}

}  // namespace
}  // namespace ridersim

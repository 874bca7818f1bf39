// The vehicle moving on its tires: energy without dissipation, coasting against rolling resistance,
// turning in place.

#include <gtest/gtest.h>

#include <cmath>

#include "rig_test_support.h"

namespace ridersim {
namespace {

using testing::accurate;
using testing::advance;
using testing::shippedVehicle;

model::RigOptions vehicleAlone() {
  model::RigOptions o;
  o.lumpedDriver = false;
  return o;
}

TEST(Rolling, FreeMotionConservesEnergyWithoutDissipation) {
  model::RigOptions options = vehicleAlone();
  options.vehicle.tireSwitches = vehicle::TireSwitches{false, false, false};
  model::Rig rig(shippedVehicle(), options);
  const vehicle::VehicleModel& v = rig.vehicle();
  SimTK::State s = rig.restingState(1.0);
  // Dropped 3 mm, pitching, rolling and yawing: the chassis swings under the axle, bounces and rocks on
  // the tire springs while the wheels slide freely on the frictionless ground. (Measured drift:
  // 3e-7 at accuracy 1e-7, 3e-8 at 1e-8, 9e-10 at 1e-10.)
  v.chassis().setQToFitTranslation(s, v.chassis().getBodyOriginLocation(s) + SimTK::Vec3(0, 3e-3, 0));
  v.chassis().setUToFitAngularVelocity(s, SimTK::Vec3(0.4, 0.8, -1.5));
  rig.system().realize(s, SimTK::Stage::Velocity);
  const double e0 = rig.system().calcEnergy(s);
  double drift = 0, swing = 0;
  advance(rig.system(), s, 5.0, accurate(1e-8), 0.05, [&](const SimTK::State& st) {
    drift = std::max(drift, std::abs(rig.system().calcEnergy(st) - e0) / std::abs(e0));
    swing = std::max(swing, std::abs(v.sensors().imu(st).pitch));
  });
  EXPECT_LT(drift, 1e-6);
  EXPECT_GT(swing, 0.05);  // it did move
}

TEST(Rolling, CoastingSlowsAtTheRateRollingResistancePredicts) {
  const vehicle::VehicleSpec spec = shippedVehicle();
  model::Rig rig(spec, vehicleAlone());
  const vehicle::VehicleModel& v = rig.vehicle();
  SimTK::State s = rig.restingState(2.0);
  // Least-squares slope of the forward speed over [0.5, 3] s (the chassis, hanging under the axle,
  // swings a little as the deceleration sets in; the fit averages the swing out).
  double st = 0, sv = 0, stt = 0, stv = 0;
  int count = 0;
  advance(rig.system(), s, 3.0, accurate(1e-6), 0.01, [&](const SimTK::State& x) {
    if (x.getTime() < 0.5) return;
    const double t = x.getTime(), vx = v.chassis().getBodyOriginVelocity(x)[0];
    st += t; sv += vx; stt += t * t; stv += t * vx; ++count;
  });
  const double slope = (count * stv - st * sv) / (count * stt - st * st);

  // By hand: the rolling moments f_v·F_z·R of both wheels (sum of F_z = weight m·g) resist the motion
  // like a force f_v·m·g·R/r at the loaded radius r, acting on the equivalent mass
  // m + 2·(J_wheel + N²·J_rotor)/r².
  const double m = 22 + 2 * spec.wheel.mass, n = spec.transmission.totalRatio();
  const double r = spec.wheel.radius - v.tireLaw().staticDeflection(m * spec.gravity / 2);
  const double spin = 2 * (spec.wheel.spinInertia + n * n * spec.motor.rotorInertia) / (r * r);
  const double f_v = spec.defaultTire().rollingResistance;
  const double expected = -f_v * m * spec.gravity * (spec.wheel.radius / r) / (m + spin);
  EXPECT_NEAR(slope, expected, 0.02 * std::abs(expected));
}

TEST(Rolling, OppositeMotorTorquesTurnTheVehicleInPlace) {
  const vehicle::VehicleSpec spec = shippedVehicle();
  model::Rig rig(spec, vehicleAlone());
  const vehicle::VehicleModel& v = rig.vehicle();
  SimTK::State s = rig.restingState();
  const double tau = 0.2;
  v.motors().setCommand(s, Side::Left, tau);   // left wheel forward, right wheel back: turns right
  v.motors().setCommand(s, Side::Right, -tau);
  double yawRateAt[2] = {0, 0}, drift = 0, tilt = 0;
  advance(rig.system(), s, 0.5, accurate(1e-6), 0.05, [&](const SimTK::State& x) {
    const SimTK::Vec3 p = v.chassis().getBodyOriginLocation(x);
    drift = std::max(drift, std::hypot(p[0], p[2]));
    const SimTK::Vec3 w = v.chassis().getBodyAngularVelocity(x);
    tilt = std::max(tilt, std::hypot(w[0], w[2]));
    if (std::abs(x.getTime() - 0.25) < 1e-9) yawRateAt[0] = v.sensors().imu(x).yawRate;
    if (std::abs(x.getTime() - 0.5) < 1e-9) yawRateAt[1] = v.sensors().imu(x).yawRate;
  });
  const double yawAcceleration = (yawRateAt[1] - yawRateAt[0]) / 0.25;

  // By hand: turning at yaw rate psi' rolls each wheel at psi'·(T/2)/r, so the motors' power gives
  // the yaw moment N·tau·T/r, less the two rolling moments f_v·F_z·R·(T/2)/r, on the inertia of the
  // chassis, the wheels carried round the axis, and the wheels and rotors spun by the turn.
  const double n = v.gearRatio(), T = spec.geometry.trackWidth, m = 22 + 2 * spec.wheel.mass;
  const double wheelLoad = m * spec.gravity / 2;
  const double r = spec.wheel.radius - v.tireLaw().staticDeflection(wheelLoad);
  const double moment = n * tau * T / r -
                        2 * spec.defaultTire().rollingResistance * wheelLoad * spec.wheel.radius * (T / 2) / r;
  const double lever = T / (2 * r);
  const double inertia = v.chassisMassProperties().yawInertia + 2 * spec.motor.rotorInertia / 2 +
                         2 * (spec.wheel.mass * T * T / 4 + spec.wheel.diameterInertia) +
                         2 * (spec.wheel.spinInertia + n * n * spec.motor.rotorInertia) * lever * lever;
  EXPECT_NEAR(yawAcceleration, -moment / inertia, 0.02 * moment / inertia);
  EXPECT_LT(yawRateAt[1], -1.0);           // turning clockwise seen from above, quickly
  EXPECT_LT(drift, 1e-3);                  // about the axle midpoint
  EXPECT_LT(tilt, 1e-3 * std::abs(yawRateAt[1]));  // about a vertical axis
}

}  // namespace
}  // namespace ridersim

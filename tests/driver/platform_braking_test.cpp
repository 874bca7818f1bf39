// A rider on a braking platform (the vehicle held still, the platform itself moved): a raised-cosine
// deceleration pulse peaking at 1.0 m/s², the magnitude of the platform perturbations standing people
// recovered from without a step in Krašna et al. 2021. The rider must keep its COM over the feet
// (within the soles' heel-to-toe extent) and each foot's centre of pressure on its sole; the peak
// COM and trunk excursions are printed for the passive and the active rider (src/driver/README.md, "The rider's
// balance").

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "driver/active_balance.h"
#include "driver_stand.h"
#include "interface/load_cells.h"

namespace ridersim::driver {
namespace {

using SimTK::Real;
using SimTK::State;
using test::Stand;

/// The platform's position along x: at rest until t0, then a deceleration a(u) = -A (1 - cos(2 pi u/T)) / 2
/// over T (a braking from A T / 2 to rest, seen from the platform), then steady.
class BrakingPulse : public SimTK::Motion::Custom::Implementation {
 public:
  BrakingPulse(double peak, double duration, double start) : a_(peak), T_(duration), t0_(start) {}
  SimTK::Motion::Level getLevel(const State&) const override { return SimTK::Motion::Position; }
  void calcPrescribedPosition(const State& s, int, Real* q) const override { q[0] = value(s.getTime(), 0); }
  void calcPrescribedPositionDot(const State& s, int, Real* v) const override { v[0] = value(s.getTime(), 1); }
  void calcPrescribedPositionDotDot(const State& s, int, Real* a) const override { a[0] = value(s.getTime(), 2); }

 private:
  double value(double t, int derivative) const {
    const double w = 2 * SimTK::Pi / T_, u = std::clamp(t - t0_, 0.0, T_), after = std::max(0.0, t - t0_ - T_);
    const double k = -0.5 * a_;
    if (derivative == 2) return t - t0_ > 0 && after == 0 ? k * (1 - std::cos(w * u)) : 0.0;
    const double v = k * (u - std::sin(w * u) / w);
    if (derivative == 1) return v;
    return k * (0.5 * u * u + (std::cos(w * u) - 1) / (w * w)) + v * after;
  }
  double a_, T_, t0_;
};

struct Excursion {
  double comForward = 0, comBackward = 0;  ///< COM over the feet relative to its start [m]
  double trunk = 0;                        ///< the torso's largest pitch in space from its start [deg]
  bool comInBase = true, copOnSoles = true;
};

Excursion brake(bool active) {
  anthropometry::SegmentSet set = test::winter175();
  Stand stand(set, true, active, 1, true);
  stand.holdActuatedJoints();
  const SimTK::MobilizedBody& platform = stand.matter.getMobilizedBody(stand.driver->attachment().platform);
  SimTK::Motion::Custom(stand.matter.updMobilizedBody(platform.getMobilizedBodyIndex()), new BrakingPulse(1.0, 1.0, 0.5));
  if (active)
    stand.system.addEventHandler(new PosturalFeedback(*stand.driver, *stand.driver->activeBalance(), test::kGravity, 1e-3));
  State& s = stand.initialise();
  stand.driver->prepareStanding(s, SimTK::Vec3(0, -0.03 * set.totalMass() * test::kGravity, 0));
  stand.system.prescribe(s);
  stand.system.project(s, 1e-12);
  const DriverModel& d = *stand.driver;
  // The base of support along x in the stance frame: the soles' heel-to-toe extent.
  double heel = 1e9, toe = -1e9;
  for (Side side : {Side::Left, Side::Right}) {
    const int foot = set.indexOf(SegmentKind::Foot, side);
    const SimTK::Transform& X_SF = d.referencePose().X_SB[foot];
    heel = std::min(heel, (X_SF * set.segments[foot].landmark("heel"))[0]);
    toe = std::max(toe, (X_SF * set.segments[foot].landmark("toe"))[0]);
  }
  auto stance = [&](const State& st) { return platform.getBodyTransform(st) * d.attachment().X_PS; };
  const SimTK::MobilizedBody& torso = stand.matter.getMobilizedBody(d.body(SegmentKind::Torso));
  const SimTK::Rotation R_torso0 = torso.getBodyRotation(s);
  const double com0 = (~stance(s) * d.wholeBodyCom(s))[0];
  SimTK::RungeKuttaMersonIntegrator integrator(stand.system);
  integrator.setAccuracy(1e-6);
  SimTK::TimeStepper stepper(stand.system, integrator);
  stepper.initialize(s);
  Excursion e;
  for (double t = 5e-3; t <= 4.0; t += 5e-3) {
    stepper.stepTo(t);
    State now = integrator.getState();
    stand.system.realize(now, SimTK::Stage::Acceleration);
    const SimTK::Transform X_SG = ~stance(now);
    const double com = (X_SG * d.wholeBodyCom(now))[0];
    e.comForward = std::max(e.comForward, com - com0);
    e.comBackward = std::min(e.comBackward, com - com0);
    e.comInBase = e.comInBase && com > heel && com < toe;
    const SimTK::Vec4 aa = (torso.getBodyRotation(now) * ~R_torso0).convertRotationToAngleAxis();
    e.trunk = std::max(e.trunk, std::abs(aa[0] * aa[3]) * 180 / SimTK::Pi);
    for (const PointLoad& foot : d.footForces(now)) {
      const interface::LoadCellReading cell =
          interface::readLoadCell(X_SG * foot.point, X_SG.R() * foot.load[0], X_SG.R() * foot.load[1]);
      e.copOnSoles = e.copOnSoles && cell.loaded() && cell.cop[0] > heel && cell.cop[0] < toe;
    }
  }
  std::printf("%s rider, 1.0 m/s2 braking pulse: COM %+.1f / %+.1f mm over the feet (base %.0f to %.0f mm from "
              "its start), trunk pitch %.2f deg\n", active ? "active" : "passive", 1e3 * e.comForward,
              1e3 * e.comBackward, 1e3 * (heel - com0), 1e3 * (toe - com0), e.trunk);
  return e;
}

TEST(PlatformBraking, TheRiderKeepsItsComAndItsFeetOnTheBase) {
  for (bool active : {false, true}) {
    const Excursion e = brake(active);
    EXPECT_TRUE(e.comInBase) << active;
    EXPECT_TRUE(e.copOnSoles) << active;
    EXPECT_GT(e.comForward, 0.0) << active;  // braking throws the body forward over the feet
  }
}

}  // namespace
}  // namespace ridersim::driver

#include "sim/fault_monitor.h"

#include <cmath>

#include <fmt/format.h>

namespace ridersim::sim {

FaultMonitor::FaultMonitor(const model::Rig& rig, double period, FaultLimits limits, RunFault& fault,
                           std::vector<std::string> bodyNames)
    : SimTK::PeriodicEventHandler(period), rig_(rig), limits_(limits), fault_(fault), bodyNames_(std::move(bodyNames)) {}

std::pair<double, SimTK::MobilizedBodyIndex> FaultMonitor::fastestBody(const SimTK::State& s) const {
  const SimTK::SimbodyMatterSubsystem& matter = rig_.system().getMatterSubsystem();
  // Squared speeds, each body's velocity and orientation read once from the state's cache: this
  // runs at every controller sample over every body.
  double fastestSq = 0;
  SimTK::MobilizedBodyIndex fastest = SimTK::GroundIndex;
  const int bodies = matter.getNumBodies();
  for (SimTK::MobilizedBodyIndex b(1); b < bodies; ++b) {
    const SimTK::MobilizedBody& body = matter.getMobilizedBody(b);
    const SimTK::SpatialVec& V = body.getBodyVelocity(s);
    const SimTK::Vec3 r = body.getBodyRotation(s) * body.getBodyMassCenterStation(s);
    const double speedSq = (V[1] + V[0] % r).normSqr();
    if (speedSq > fastestSq) {
      fastestSq = speedSq;
      fastest = b;
    }
  }
  return {std::sqrt(fastestSq), fastest};
}

namespace {
/// A fault that ends the run, with the name of its event (events.csv, the run status).
RunFault fault(RunEventKind kind, double time, std::string message) {
  return {true, kind, time, std::move(message)};
}
}  // namespace

RunFault FaultMonitor::check(const SimTK::State& s) const {
  RunFault f;
  f.time = s.getTime();
  const SimTK::Vector& q = s.getQ();
  const SimTK::Vector& u = s.getU();
  for (int i = 0; i < q.size(); ++i)
    if (!std::isfinite(q[i]))
      return fault(RunEventKind::Diverged, f.time, fmt::format("generalized coordinate {} is not finite", i));
  for (int i = 0; i < u.size(); ++i)
    if (!std::isfinite(u[i]))
      return fault(RunEventKind::Diverged, f.time, fmt::format("generalized speed {} is not finite", i));

  const auto [speed, body] = fastestBody(s);
  if (speed > limits_.divergedSpeed)
    return fault(RunEventKind::Diverged, f.time,
                 fmt::format("the {} moves at {:.1f} m/s, beyond the {:.0f} m/s no force of the model can "
                             "reach: a numerical divergence, not a fall",
                             body < int(bodyNames_.size()) ? bodyNames_[body] : fmt::format("body {}", int(body)),
                             speed, limits_.divergedSpeed));

  const vehicle::VehicleModel& v = rig_.vehicle();
  const vehicle::ImuReading imu = v.sensors().imu(s);
  if (std::abs(imu.pitch) > limits_.fallPitch)
    return fault(RunEventKind::Fell, f.time,
                 fmt::format("chassis pitch {:.1f}° is beyond the {:.0f}° fall limit", imu.pitch * 180 / SimTK::Pi,
                             limits_.fallPitch * 180 / SimTK::Pi));
  // Over a wheel the base stays clear of the ground and the wheels' discs still carry it, so only
  // the roll tells a vehicle lying on its side from one standing.
  if (std::abs(imu.roll) > limits_.fallRoll)
    return fault(RunEventKind::Fell, f.time,
                 fmt::format("chassis roll {:.1f}° is beyond the {:.0f}° fall limit: the vehicle tipped over "
                             "its {} wheel", imu.roll * 180 / SimTK::Pi, limits_.fallRoll * 180 / SimTK::Pi,
                             imu.roll > 0 ? "right" : "left"));
  // The chassis is on the ground once the bottom of its base is below the surface. The handlebar's top
  // is not checked: falling forward or back it passes the pitch limit first, on its side the roll limit.
  const vehicle::VehicleGeometry& g = v.spec().geometry;
  const double baseBottom = g.platformTopAboveAxle - g.platformThickness - g.baseHeight;
  for (double x : {-0.5 * g.baseLength, 0.5 * g.baseLength}) {
    const SimTK::Vec3 corner = v.chassis().findStationLocationInGround(s, SimTK::Vec3(x, baseBottom, 0));
    const double ground = v.ground().height(corner[0], corner[2]);
    if (corner[1] < ground)
      return fault(RunEventKind::Fell, f.time,
                   fmt::format("the chassis base touches the ground (corner {:.3f} m below its surface)",
                               ground - corner[1]));
  }
  f.happened = false;
  return f;
}

void FaultMonitor::handleEvent(SimTK::State& state, SimTK::Real, bool& shouldTerminate) const {
  rig_.system().realize(state, SimTK::Stage::Velocity);
  const RunFault f = check(state);
  if (f.happened && !fault_.happened) {
    fault_ = f;
    shouldTerminate = true;
  }
}

}  // namespace ridersim::sim

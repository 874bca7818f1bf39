#include "sim/disturbance_monitor.h"

#include "anthropometry/segment.h"
#include "sim/run_results.h"
#include "sim/run_stages.h"
#include "vehicle/chassis_heading.h"

#include <cmath>
#include <limits>

namespace ridersim::sim {

namespace {

constexpr double kSameSample = 1e-9;

SimTK::Vec3 forwardOnGround(const SimTK::MobilizedBody& chassis, const SimTK::State& s) {
  return vehicle::chassisHeadingOnGround(chassis.getBodyRotation(s));
}

SimTK::Vec3 groundPoint(const SimTK::Vec3& p) { return {p[0], 0, p[2]}; }

}  // namespace

DisturbanceMonitor::DisturbanceMonitor(const model::Rig& rig, const control::ControllerMemory& memory, const model::ExternalForces& forces,
                                       std::vector<model::ExternalForceSpec> specs, double period)
    : SimTK::PeriodicEventHandler(period), rig_(rig), memory_(memory), forces_(forces), specs_(std::move(specs)) {
  out_.assign(specs_.size(), DisturbanceResponse{});
  for (std::size_t k = 0; k < specs_.size(); ++k) {
    DisturbanceResponse& r = out_[k];
    r.start = specs_[k].pulse.start;
    r.end = specs_[k].pulse.end();
    r.windowEnd = std::numeric_limits<double>::infinity();
    for (const model::ExternalForceSpec& other : specs_)
      if (other.pulse.start > r.start + kSameSample) r.windowEnd = std::min(r.windowEnd, other.pulse.start);
  }
}

void DisturbanceMonitor::observeOne(const SimTK::State& s, int k) const {
  DisturbanceResponse& r = out_[k];
  const double t = s.getTime();
  if (t < r.start - kSameSample || t > r.windowEnd + kSameSample) return;
  const SimTK::MobilizedBody& chassis = rig_.vehicle().chassis();
  const double pitch = rig_.vehicle().sensors().imu(s).pitch;
  const SimTK::Vec3 p = groundPoint(chassis.getBodyOriginLocation(s));
  const double speed = ~chassis.getBodyOriginVelocity(s) * forwardOnGround(chassis, s);
  const double speedError = speed - memory_.speedReference(s), reference = memory_.positionReference(s);
  if (!r.observed) {
    r.observed = true;
    r.pitch0 = pitch;
    r.speedError0 = speedError;
    r.reference0 = reference;
    r.position0 = p;
    r.heading0 = forwardOnGround(chassis, s);
    r.lastUnsettled = t;
  }
  const SimTK::Vec3 f = forces_.force(s, k);
  if (r.direction.norm() == 0 && f.norm() > 0) r.direction = f / f.norm();
  const double dPitch = pitch - r.pitch0, dSpeed = speedError - r.speedError0;
  const double offset = ~(p - r.position0) * r.heading0 - (reference - r.reference0);
  if (std::abs(dPitch) > r.peakPitch) {
    r.peakPitch = std::abs(dPitch);
    r.peakPitchTime = t;
  }
  r.peakSpeedChange = std::max(r.peakSpeedChange, std::abs(dSpeed));
  if (std::abs(offset) > r.travel) {
    r.travel = std::abs(offset);
    r.travelTime = t;
  }
  const model::ExternalForceSpec& spec = specs_[k];
  if (t <= r.end + kSameSample || std::abs(dSpeed) >= spec.settleSpeed || std::abs(dPitch) >= spec.settlePitch)
    r.lastUnsettled = t;
  r.lastTime = t;
  r.finalOffset = offset;
}

void DisturbanceMonitor::observe(const SimTK::State& s) const {
  rig_.system().realize(s, SimTK::Stage::Velocity);
  for (int k = 0; k < static_cast<int>(out_.size()); ++k) observeOne(s, k);
}

void DisturbanceMonitor::handleEvent(SimTK::State& state, SimTK::Real, bool&) const { observe(state); }

bool settled(const DisturbanceResponse& r, const model::ExternalForceSpec& spec) {
  return r.observed && r.lastTime - r.lastUnsettled >= spec.settleHold - kSameSample;
}

namespace {

std::array<double, 3> arrayOf(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

std::string segmentText(const model::SegmentRef& s) { return anthropometry::segmentName(s.kind, s.side); }

ForceResult forceResultOf(const model::ExternalForceSpec& f, const model::AppliedForce& a, const DisturbanceResponse& r,
                          double totalMass) {
  ForceResult out{f.key,           segmentText(f.segment), f.kind,          arrayOf(a.station),
                  arrayOf(r.direction), f.pulse.magnitude, f.pulse.start, f.pulse.rise,
                  f.pulse.hold,    f.pulse.fall,          f.pulse.end(),   f.pulse.impulse(),
                  f.pulse.impulse() / totalMass, {}};
  if (!r.observed) return out;
  const bool calm = settled(r, f);
  out.response = ResponseResult{r.lastTime,   r.peakPitch,     r.peakPitchTime, r.peakSpeedChange,
                                r.travel,     r.travelTime,    r.finalOffset,   calm,
                                f.settleSpeed, f.settlePitch,  {}};
  if (calm) out.response->settlingTime = r.lastUnsettled - r.start;
  return out;
}

}  // namespace

void DisturbanceMonitor::writeResults(RunResults& results, const PreparedRun& run, RunStatus) const {
  if (!results.disturbances) return;
  for (std::size_t k = 0; k < specs_.size(); ++k)
    results.disturbances->forces.push_back(forceResultOf(specs_[k], forces_.applied()[k], out_[k], run.totalMass));
}

DisturbancesResult disturbancesResultOf(const model::DisturbanceSpec& spec, double payloadMass, double totalMass) {
  DisturbancesResult out;
  for (const model::PayloadSpec& p : spec.payloads)
    out.payloads.push_back({p.key,
                            p.mount == model::PayloadMount::Segment ? segmentText(p.segment) : std::string(nameOf(p.mount)),
                            p.mass, p.position});
  out.payloadMass = payloadMass;
  out.totalMass = totalMass;
  return out;
}

}  // namespace ridersim::sim

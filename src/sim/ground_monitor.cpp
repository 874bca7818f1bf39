#include "sim/ground_monitor.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "sim/run_results.h"
#include "sim/run_stages.h"

namespace ridersim::sim {

namespace {
// Settled: both wheels loaded, and slipping less than the tire set's static-friction slip (the end of
// the friction curve's linear part), for this long: longer than a bounce of the vehicle on its tires
// and than the controller's transient after landing.
constexpr double kSettleTime = 1.0;  // [s]
}  // namespace

GroundMonitor::GroundMonitor(const model::Rig& rig, const ground::GroundSpec& ground, double period)
    : SimTK::PeriodicEventHandler(period), rig_(rig), period_(period) {
  for (std::size_t k = 0; k < ground.features.size(); ++k) {
    const ground::HeightFeature& f = ground.features[k];
    if (f.shape == ground::HeightFeature::Shape::Bump) continue;  // smooth: no edge to meet
    encounters_.push_back({static_cast<int>(k)});
    features_.push_back(f);
  }
  grippingSince_.assign(encounters_.size(), -1);
}

void GroundMonitor::handleEvent(SimTK::State& s, SimTK::Real, bool&) const {
  const vehicle::VehicleModel& v = rig_.vehicle();
  rig_.system().realize(s, SimTK::Stage::Velocity);
  const double R = v.spec().wheel.radius;
  double load = 0, slip = 0;
  bool saturated = false, bothLoaded = true;
  std::array<SimTK::Vec3, 2> centres;  // the wheels' centres
  for (Side side : kBothSides) {
    centres[static_cast<std::size_t>(side)] = v.wheel(side).getBodyOriginLocation(s);
    double wheelLoad = 0;  // every contact's, as TireForce::load()
    for (const vehicle::TireContact& c : v.tire(side).contacts(s)) {
      wheelLoad += c.normalForce;
      slip = std::max(slip, std::abs(c.slipSpeed));
    }
    load = std::max(load, wheelLoad);
    bothLoaded = bothLoaded && wheelLoad > 0;
    saturated = saturated || v.motors().output(s, side).saturated();
  }
  const double pitch = std::abs(v.sensors().imu(s).pitch);
  const bool gripping = bothLoaded && slip < v.tireLaw().spec().vMuStatic;
  for (std::size_t k = 0; k < encounters_.size(); ++k) {
    FeatureEncounter& e = encounters_[k];
    if (e.settled) continue;
    // An edge at an angle crosses each wheel's path at its own x.
    const ground::HeightFeature& f = features_[k];
    const auto beyond = [&](const SimTK::Vec3& c, double d, double margin) { return c[0] >= f.xAt(d, c[2]) + margin; };
    const bool anyReached = beyond(centres[0], 0, -R) || beyond(centres[1], 0, -R);
    if (!e.reached && anyReached) {
      e.reached = true;
      e.reachTime = s.getTime();
      e.loadBefore = load;
    }
    if (!e.reached) continue;
    e.peakLoad = std::max(e.peakLoad, load);
    e.motorsSaturated = e.motorsSaturated || saturated;
    e.maxSlipSpeed = std::max(e.maxSlipSpeed, slip);
    e.maxAbsPitch = std::max(e.maxAbsPitch, pitch);
    if (load == 0) e.airborneTime += period_;
    if (!e.passed && beyond(centres[0], f.end(), R) && beyond(centres[1], f.end(), R)) {
      e.passed = true;
      e.passTime = s.getTime();
    }
    if (!e.passed) continue;
    if (!gripping) {
      grippingSince_[k] = -1;
    } else if (grippingSince_[k] < 0) {
      grippingSince_[k] = s.getTime();
    } else if (s.getTime() - grippingSince_[k] >= kSettleTime) {
      e.settled = true;
      e.settleTime = s.getTime();
    }
  }
}

namespace {

ObstacleOutcome obstacleOutcome(const FeatureEncounter& e, RunStatus status) {
  if (!e.reached) return ObstacleOutcome::NotReached;
  if (status == RunStatus::Fell && !e.settled) return ObstacleOutcome::Fell;
  return e.passed ? ObstacleOutcome::Passed : ObstacleOutcome::Stopped;
}

std::vector<ObstacleReason> obstacleReasons(const FeatureEncounter& e, RunStatus status) {
  std::vector<ObstacleReason> out;
  if (!e.reached || (e.passed && (e.settled || status != RunStatus::Fell))) return out;
  if (e.airborneTime > 0) out.push_back(ObstacleReason::Airborne);
  // A wheel spinning on its contact: more than a walking pace of slip.
  if (e.maxSlipSpeed > 0.5) out.push_back(ObstacleReason::Traction);
  if (e.motorsSaturated) out.push_back(ObstacleReason::TorqueLimit);
  if (status == RunStatus::Fell) out.push_back(ObstacleReason::Pitch);
  return out;
}

}  // namespace

FeatureResult featureResultOf(const FeatureEncounter& e, const ground::HeightFeature& f, RunStatus status) {
  FeatureResult r;
  r.shape = f.shape;
  r.x = f.x;
  r.height = f.height;
  r.outcome = obstacleOutcome(e, status);
  r.reasons = obstacleReasons(e, status);
  r.reached = e.reached;
  r.passed = e.passed;
  if (e.reached)
    r.encounter = ReachedFeature{e.reachTime,    e.loadBefore,   e.peakLoad,     e.motorsSaturated,
                                 e.maxSlipSpeed, e.maxAbsPitch,  e.airborneTime, e.settled};
  if (e.passed) r.passTime = e.passTime;
  if (e.settled) r.settleTime = e.settleTime;
  return r;
}

void GroundMonitor::writeResults(RunResults& results, const PreparedRun& run, RunStatus status) const {
  if (!results.ground) return;  // a scenario without a ground file has no section to fill
  const std::vector<ground::HeightFeature>& features = run.model.inputs.ground.features;
  for (const FeatureEncounter& e : encounters_)
    results.ground->features.push_back(featureResultOf(e, features[static_cast<std::size_t>(e.feature)], status));
}

}  // namespace ridersim::sim

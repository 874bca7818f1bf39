#include "sim/run_summary.h"

#include <algorithm>
#include <filesystem>

#include "core/field_json.h"
#include "control/safety_action.h"

namespace ridersim::sim {

namespace {

ComplexList complexList(const std::vector<control::Pole>& poles) {
  ComplexList out;
  for (const control::Pole& p : poles) out.push_back({p.real(), p.imag()});
  return out;
}

/// The scenario file as summary.json records it: absolute, so that `ridersim render` finds it from
/// any working folder. A scenario parsed from text has no file and keeps its name.
std::string scenarioFileForSummary(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return file;
  return std::filesystem::absolute(file, ec).lexically_normal().string();
}

YawLoopResult yawLoopOf(const control::BalanceControllerSettings& cs) {
  const control::YawAxis axis = cs.yawAxis();
  const double K = control::yawRateGain(axis, cs.product.yaw.bandwidth);
  return {cs.yawInertia, axis.inertia, K, K * cs.product.yaw.headingBandwidth, cs.tippingAcceleration};
}

GainsResult gainsOf(const GainChoice& g, const std::vector<control::Pole>& poles) {
  GainsResult r{g.used, g.designed, g.source, complexList(poles), complexList(g.design.closedLoopEigenvalues), {}, {}};
  if (g.riderless) {
    const control::PlanarParameters& alone = g.riderless->parameters;
    Row4 row;
    for (int i = 0; i < 4; ++i) row[i] = g.riderless->gains(i);
    r.riderless = RiderlessResult{row, {alone.bodyMass, alone.bodyInertia, alone.comHeight}};
  }
  return r;
}

TiltBackResult tiltBackOf(const scenario::TiltBackSpec& spec, const RunPeaks& p) {
  TiltBackResult r{spec.speedLimit, p.maxTilt, p.firstTiltTime.has_value(), {}};
  if (p.firstTiltTime)
    r.figures = TiltedFigures{*p.firstTiltTime, p.maxSpeedSinceTilt, p.maxSpeedSinceTilt / spec.speedLimit - 1};
  return r;
}

/// The scripted fault; its time to rest is the stop monitor's (StopMonitor::writeResults).
FaultResult faultOf(const scenario::VehicleFaultSpec& spec, const control::EventLog& log) {
  FaultResult r{spec.time, spec.action, {}};
  if (spec.action != control::SafetyAction::ControlledShutdown) return r;
  ShutdownResult s{spec.stopWithin, spec.holdAtRest, spec.restMargin, {}, {}};
  if (const control::RunEvent* e = log.first(RunEventKind::PoweredOff)) s.poweredOff = e->time;
  r.shutdown = s;
  return r;
}

SafetyResult safetyOf(const PreparedRun& run) {
  const scenario::SafetySpec& spec = run.scenario.safety;
  const RunPeaks& p = run.recorder->peaks();
  const control::EventLog& log = *run.log;
  SafetyResult s;
  s.enabled = spec.enabled;
  s.detectors = spec.detectors;
  s.forceRiseThreshold = spec.forceRiseThreshold;
  s.pitchLimit = spec.pitchLimit;
  s.staticPlatformForce = run.staticPlatformForce;
  s.peakPlatformForceRise = p.maxPlatformForceRise;
  for (RunEventKind kind : control::kSafetyTriggers)
    if (const control::RunEvent* e = log.first(kind); e && !s.trigger) s.trigger = SafetyTrigger{kind, e->time, e->value};
  s.triggered = s.trigger.has_value();
  if (const control::RunEvent* e = log.first(RunEventKind::PitchLimitShutdown))
    s.shutdown = PitchShutdown{true, e->time, e->value};
  if (p.braking)
    s.braking =
        BrakingPitch{p.maxAbsPitchWhileBraking, spec.maxBrakingPitch, p.maxAbsPitchWhileBraking < spec.maxBrakingPitch};
  if (spec.tiltBack.enabled) s.tiltBack = tiltBackOf(spec.tiltBack, p);
  if (spec.fault.enabled) s.fault = faultOf(spec.fault, log);
  return s;
}

/// The gravity a hand load is read against as a share of body weight [m/s²] (the study's columns
/// have always used this rounded value).
constexpr double kBodyWeightGravity = 9.81;

DriverInterfaceResult driverInterfaceOf(const RunPeaks& p, const control::EventLog& log, double driverMass) {
  DriverInterfaceResult r;
  r.minFootNormal = {p.minFootNormal[0], p.minFootNormal[1]};
  r.maxHandLoad = p.maxHandLoad;
  if (driverMass > 0) r.maxHandLoadShare = p.maxHandLoad / (driverMass * kBodyWeightGravity);
  for (InterfaceEvents& e : r.events) {
    e.count = log.count(e.kind);
    if (const control::RunEvent* first = log.first(e.kind)) e.first = first->time;
  }
  r.feetStoodThroughout = !log.first(RunEventKind::FootLiftOff) && !log.first(RunEventKind::FootSlip);
  return r;
}

/// The contact forces' peaks: per joint and side, and each joint's larger side in body weights.
ContactForceResult contactForcesOf(const ContactForcePeaks& p, double bodyWeight) {
  ContactForceResult r;
  r.maxReserve = p.maxReserve;
  r.unsolvedLegs = p.unsolvedLegs;
  for (const auto& [key, force] : p.maxForce) {
    r.joints[key] = {force, force / bodyWeight};
    for (auto [joint, share] : {std::pair<const char*, std::optional<double>*>{"knee", &r.knee}, {"hip", &r.hip},
                                {"ankle", &r.ankle}})
      if (key.rfind(std::string(joint) + "_", 0) == 0) *share = std::max(share->value_or(0), force / bodyWeight);
  }
  return r;
}

PeaksResult peaksOf(const RunPeaks& p, double bodyWeight) {
  PeaksResult r;
  r.maxAbsPitch = p.maxAbsPitch;
  r.maxAbsMotorTorque = p.maxAbsMotorTorque;
  r.maxAbsWheelTorque = p.maxAbsWheelTorque;
  r.maxAbsTotalWheelTorque = p.maxAbsTotalWheelTorque;
  r.saturatedFraction = p.saturatedFraction;
  r.maxAbsSlipSpeed = p.maxAbsSlipSpeed;
  r.maxFrictionUse = p.maxFrictionUse;
  r.maxAbsYaw = p.maxAbsYaw;
  r.minTireLoad = p.minTireLoad;
  r.prescribedJointTorques = p.maxActuatorTorque;
  for (const auto& [key, force] : p.maxJointForce) r.jointLoads[key] = {force, p.maxJointMoment.at(key)};
  for (auto& [joint, peak] : r.mainJoints)
    for (const std::string& key : {joint, joint + "_left", joint + "_right"})
      if (const auto it = r.jointLoads.find(key); it != r.jointLoads.end()) {
        peak.force = std::max(peak.force.value_or(it->second.force), it->second.force);
        peak.moment = std::max(peak.moment.value_or(it->second.moment), it->second.moment);
      }
  if (p.contactForces) r.contactForces = contactForcesOf(*p.contactForces, bodyWeight);
  return r;
}

PerformanceResult performanceOf(const PreparedRun& run, double simulated, double wall, const SimTK::Integrator& integ) {
  const double controllerWall = run.controller->wallTime(), recording = run.recorder->wallTime();
  return {wall,
          wall > 0 ? simulated / wall : 0.0,
          run.integration.fixedStep,
          run.stiffestRate,
          run.scenario.simulation.integrator,
          integ.getNumStepsTaken(),
          integ.getNumStepsAttempted(),
          integ.getNumRealizations(),
          integ.getNumProjections(),
          integ.getNumErrorTestFailures(),
          {controllerWall, recording, wall - controllerWall - recording}};
}

}  // namespace

RunResults resultsOf(const PreparedRun& run, const SimulatedRun& result, double wall, const SimTK::Integrator& integ) {
  const scenario::Scenario& sc = run.scenario;
  const BuiltModel& m = run.model;
  const control::PlanarParameters& planar = run.planar;
  const RecordedMotion& last = run.recorder->last();
  RunResults r;
  r.scenario = sc.name;
  r.description = sc.description;
  r.scenarioFile = scenarioFileForSummary(sc.sourceFile);
  for (const scenario::ScenarioOverride& o : sc.overrides) r.overrides.push_back(o.key + "=" + o.value);
  r.status = result.status;
  r.message = result.message;
  r.endTime = result.endTime;
  r.duration = sc.simulation.duration;
  r.subject = {sc.subject.height, sc.subject.mass, std::string(nameOf(sc.subject.sex)), sc.subject.table};
  r.driver = {m.driver->modelName(), sc.driver.motionFile, m.driver->mass(), m.inputs.jointStiffnessFactor(), {}};
  for (const anthropometry::Segment& g : m.inputs.segments.segments)
    r.driver.segments[g.name()] = {g.mass, {g.com[0], g.com[1], g.com[2]}, {g.inertia[0], g.inertia[1], g.inertia[2]}};
  r.vehicle = {sc.vehicle.file, m.inputs.tireSet};
  if (!sc.groundFile.empty()) r.ground = GroundResult{sc.groundFile, m.inputs.ground.name, {}, {}};
  r.planar = {{planar.bodyMass, planar.bodyInertia, planar.comHeight},
              planar.wheelMass,
              planar.wheelInertia,
              planar.wheelRadius};
  r.gains = gainsOf(run.gains, sc.controller.poles);
  if (run.controllerSettings.kind == control::ControllerKind::Product) r.gains.yawLoop = yawLoopOf(run.controllerSettings);
  r.safety = safetyOf(run);
  r.driverInterface = driverInterfaceOf(run.recorder->peaks(), *run.log, m.driver->mass());
  r.peaks = peaksOf(run.recorder->peaks(), m.driver->mass() * m.rig->vehicle().spec().gravity);
  if (!sc.disturbances.empty())
    r.disturbances = disturbancesResultOf(sc.disturbances, m.disturbances.payloadMass, run.totalMass);
  r.final = {last.time, last.x, last.z, last.speed, last.yawRate};
  r.performance = performanceOf(run, result.endTime, wall, integ);
  for (const Diagnostic& d : m.inputs.warnings) r.warnings.push_back(d.format());
  for (const RunMonitor* monitor : run.monitors) monitor->writeResults(r, run, result.status);
  return r;
}

nlohmann::json summaryOf(const PreparedRun& run, const SimulatedRun& result, double wall,
                         const SimTK::Integrator& integ) {
  nlohmann::json summary = fields::toJson(resultsOf(run, result, wall, integ));
  summary["scenario_settings"] = fields::toJson(run.scenario);  // every setting, in the file's keys and units
  return summary;
}

}  // namespace ridersim::sim

#include "sim/run_summary.h"

#include <filesystem>

#include "core/field_json.h"
#include "core/units.h"
#include "sim/grade_statics.h"

namespace ridersim {

namespace {

nlohmann::json complexList(const std::vector<Pole>& poles) {
  nlohmann::json out = nlohmann::json::array();
  for (const Pole& p : poles) out.push_back({p.real(), p.imag()});
  return out;
}

nlohmann::json rowOf(const std::array<double, 4>& a) { return {a[0], a[1], a[2], a[3]}; }

/// The scenario file as summary.json records it: absolute, so that `ridersim render` finds it from
/// any working folder. A scenario parsed from text has no file and keeps its name.
std::string scenarioFileForSummary(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return file;
  return std::filesystem::absolute(file, ec).lexically_normal().string();
}

/// Each panic detector's threshold, peak statistic and the time it would have fired (empty: never),
/// whether it acted or not (control/panic_detectors.h): the trade-off over thresholds without rerunning.
nlohmann::json panicDetectorsJson(const PanicDetectors& d) {
  nlohmann::json out = nlohmann::json::object();
  const char* units[] = {"N", "share_of_standing", "N_per_s"};
  for (PanicDetectorKind k : kPanicDetectors) {
    const PanicDetectorRecord& r = d.record(k);
    const std::string unit = units[static_cast<int>(k)];
    nlohmann::json e = {{"threshold_" + unit, d.threshold(k)},
                        {"peak_" + unit, r.peak > -1e299 ? nlohmann::json(r.peak) : nlohmann::json(nullptr)},
                        {"would_fire", r.fireTime.has_value()}};
    if (r.fireTime) e["would_fire_time_s"] = *r.fireTime;
    out[std::string(nameOf(k))] = e;
  }
  return out;
}

/// The braking and the stop, from the stop monitor (one source: the stop time is the `stopped` event's).
/// What became of the vehicle at a step or pothole: passed (and settled), stopped before it, or fallen
/// there (before it settled after passing counts: a vehicle thrown off the ground by a kerb that
/// lands with its wheels spinning falls because of the kerb).
std::string obstacleOutcome(const FeatureEncounter& e, RunStatus status) {
  if (!e.reached) return "not reached";
  if (status == RunStatus::Fell && !e.settled) return "fell";
  return e.passed ? "passed" : "stopped";
}

/// Why, from what happened between reaching the feature and settling (or the end of the run).
nlohmann::json obstacleReasons(const FeatureEncounter& e, RunStatus status) {
  nlohmann::json out = nlohmann::json::array();
  if (!e.reached || (e.passed && (e.settled || status != RunStatus::Fell))) return out;
  if (e.airborneTime > 0) out.push_back("thrown off the ground");
  // A wheel spinning on its contact: more than a walking pace of slip.
  if (e.maxSlipSpeed > 0.5) out.push_back("traction");
  if (e.motorsSaturated) out.push_back("torque limit");
  if (status == RunStatus::Fell) out.push_back("pitch");
  return out;
}

/// The statics the grade report is read against, from the model's vehicle and the run's total mass
/// (payloads included): r is R less the tire's static deflection under half the whole weight.
GradeStatics gradeStaticsOf(const VehicleModel& v, double totalMass) {
  const double weight = totalMass * v.spec().gravity, R = v.spec().wheel.radius;
  return {weight, R - v.tireLaw().staticDeflection(weight / 2), R, v.tireLaw().spec().rollingResistance};
}

/// A grade [-] in percent; an empty one (no limit) as null.
nlohmann::json percentOrNull(const std::optional<double>& grade) {
  return grade ? nlohmann::json(100 * *grade) : nlohmann::json(nullptr);
}

/// What the drive can give at a wheel (a motor's limits through the gear).
nlohmann::json driveLimitsJson(const VehicleModel& v) {
  const MotorSpec& motor = v.spec().motor;
  return {{"peak_torque_at_wheel_Nm", motor.peakTorque * v.gearRatio()},
          {"rated_torque_at_wheel_Nm", motor.ratedTorque * v.gearRatio()},
          {"rated_power_W", motor.ratedPower}};
}

/// The statics' parameters and the steepest grades they say both wheels hold with the drive's torques.
nlohmann::json gradeStaticsJson(const VehicleModel& v, const GradeStatics& statics) {
  const double peak = v.spec().motor.peakTorque * v.gearRatio(), rated = v.spec().motor.ratedTorque * v.gearRatio();
  return {{"weight_N", statics.weight},
          {"wheel_radius_m", statics.wheelRadius},
          {"loaded_radius_m", statics.loadedRadius},
          {"rolling_resistance", statics.rollingResistance},
          {"steepest_grade_at_rated_torque_percent", percentOrNull(statics.steepestGrade(2 * rated))},
          {"steepest_grade_at_peak_torque_percent", percentOrNull(statics.steepestGrade(2 * peak))},
          // What the tire set's grip holds (a friction zone's may differ), for when the drive is not
          // the limit: the contacts carry the weight's component along the slope, W·sin(beta), on the
          // normal load W·cos(beta), so tan(beta) <= mu_s (the rolling resistance is a moment about
          // the axle, not a contact force).
          {"steepest_grade_at_static_friction_percent", 100 * v.tireLaw().spec().muStatic}};
}

/// One class of samples (uphill, downhill, level): torques per wheel against the drive's limits, the
/// motors' power, and the statics' torque at the grades met, to compare with.
nlohmann::json gradeStretchJson(const GradeStretch& g, double period, const VehicleModel& v,
                                const GradeStatics& statics) {
  nlohmann::json j = {{"samples", g.samples}, {"time_s", g.samples * period}};
  if (g.samples == 0) return j;
  const MotorSpec& motor = v.spec().motor;
  const double peak = motor.peakTorque * v.gearRatio(), rated = motor.ratedTorque * v.gearRatio();
  const double n = g.samples, meanGrade = g.gradeSum / n;
  nlohmann::json wheels = nlohmann::json::object();
  for (Side side : kBothSides) {
    const int k = sideIndex(side);
    wheels[sideName(side)] = {{"peak_abs_torque_Nm", g.peakAbsTorque[k]},
                              {"share_of_peak_torque", g.peakAbsTorque[k] / peak},
                              {"share_of_rated_torque", g.peakAbsTorque[k] / rated},
                              {"mean_torque_Nm", g.torqueSum[k] / n}};
  }
  j.update({{"steepest_grade_percent", 100 * g.steepestGrade},
            {"mean_grade_percent", 100 * meanGrade},
            {"wheels", wheels},
            {"mean_wheel_torque_Nm", (g.torqueSum[0] + g.torqueSum[1]) / (2 * n)},
            {"statics_wheel_torque_at_mean_grade_Nm", statics.torqueOn(meanGrade) / 2},
            {"statics_wheel_torque_at_steepest_grade_Nm", statics.torqueOn(g.steepestGrade) / 2},
            {"mean_motor_power_W", g.powerSum / (2 * n)},
            {"peak_driving_power_W", g.peakDrivingPower},
            {"peak_driving_power_share_of_rated_power", g.peakDrivingPower / motor.ratedPower},
            {"peak_braking_power_W", g.peakBrakingPower},
            // The magnitude: a share of the rating, whichever way the power flows.
            {"peak_braking_power_share_of_rated_power", -g.peakBrakingPower / motor.ratedPower},
            {"motor_saturated_fraction", g.saturatedSamples / n}});
  return j;
}

nlohmann::json gradesJson(const GradeRecord& record, const VehicleModel& v, double totalMass) {
  const GradeStatics statics = gradeStaticsOf(v, totalMass);
  nlohmann::json j = {{"threshold_percent", 100 * kSlopeGradeThreshold},
                      {"drive", driveLimitsJson(v)},
                      {"statics", gradeStaticsJson(v, statics)}};
  const char* names[] = {"uphill", "downhill", "level"};
  for (GradeClass c : kGradeClasses)
    j[names[static_cast<int>(c)]] = gradeStretchJson(record.of(c), record.period, v, statics);
  return j;
}

nlohmann::json groundJson(const std::string& file, const ground::GroundSpec& spec,
                          const std::vector<FeatureEncounter>& encounters, RunStatus status) {
  nlohmann::json features = nlohmann::json::array();
  for (const FeatureEncounter& e : encounters) {
    const ground::HeightFeature& f = spec.features[static_cast<std::size_t>(e.feature)];
    nlohmann::json one = {{"shape", f.shape == ground::HeightFeature::Shape::Step ? "step" : "pothole"},
                          {"x_m", f.x},
                          {"height_m", f.height},
                          {"outcome", obstacleOutcome(e, status)},
                          {"reasons", obstacleReasons(e, status)},
                          {"reached", e.reached},
                          {"passed", e.passed}};
    if (e.reached)
      one.update({{"reach_time_s", e.reachTime},
                  {"wheel_load_before_N", e.loadBefore},
                  {"peak_wheel_load_N", e.peakLoad},
                  {"motors_saturated", e.motorsSaturated},
                  {"max_slip_speed_m_per_s", e.maxSlipSpeed},
                  {"max_abs_pitch_deg", e.maxAbsPitch * units::kDegreesPerRadian},
                  {"airborne_s", e.airborneTime},
                  {"settled", e.settled}});
    if (e.passed) one["pass_time_s"] = e.passTime;
    if (e.settled) one["settle_time_s"] = e.settleTime;
    features.push_back(one);
  }
  return {{"file", file}, {"name", spec.name}, {"features", features}};
}

nlohmann::json stopJson(const StopRecord& r, const SafetySpec& spec) {
  nlohmann::json j = {{"braking_start_time_s", r.brakingStartTime},
                      {"braking_deceleration_m_per_s2", spec.brakingDeceleration},
                      {"stopped", r.stopped},
                      {"distance_to_final_rest_m", r.restDistance},
                      {"furthest_progress_m", r.furthest},
                      {"roll_back_m", r.rollBack}};
  if (!r.stopped) return j;
  j["stop_time_s"] = r.stopTime;
  j["stopping_distance_m"] = r.stoppingDistance;
  j["max_distance_from_stop_m"] = r.maxExcursion;
  j["hold_check_s"] = spec.holdCheckTime;
  j["hold_tolerance_m"] = spec.holdTolerance;
  j["observed_after_stop_s"] = r.observedAfterStop;
  j["max_distance_from_stop_in_check_m"] = r.maxExcursionInWindow;
  // Held: observed for the whole check and never further than the tolerance from the stop point.
  j["held"] = r.observedAfterStop >= spec.holdCheckTime - 1e-9 && r.maxExcursionInWindow <= spec.holdTolerance;
  return j;
}

/// The speed limiter: how far over its limit the speed went once the platform had tilted back.
nlohmann::json tiltBackJson(const TiltBackSpec& spec, const RunPeaks& p) {
  nlohmann::json j = {{"speed_limit_m_per_s", spec.speedLimit},
                      {"tilted", p.firstTiltTime.has_value()},
                      {"max_tilt_deg", p.maxTilt * units::kDegreesPerRadian}};
  if (!p.firstTiltTime) return j;
  j["first_tilt_time_s"] = *p.firstTiltTime;
  j["max_speed_since_first_tilt_m_per_s"] = p.maxSpeedSinceTilt;
  j["max_speed_over_limit_percent"] = 100 * (p.maxSpeedSinceTilt / spec.speedLimit - 1);
  return j;
}

/// A scripted vehicle fault: when, what the vehicle did, and whether a controlled shutdown came to rest
/// within its time and switched the motors off.
nlohmann::json faultJson(const VehicleFaultSpec& spec, const StopRecord& stop, const EventLog& log) {
  nlohmann::json j = {{"time_s", spec.time}, {"action", std::string(nameOf(spec.action))}};
  if (spec.action != SafetyAction::ControlledShutdown) return j;
  j["stop_within_s"] = spec.stopWithin;
  j["hold_at_rest_s"] = spec.holdAtRest;
  j["rest_margin_s"] = spec.restMargin;
  if (stop.stopped) {
    j["time_to_rest_s"] = stop.stopTime - spec.time;
    j["at_rest_within_time"] = stop.stopTime - spec.time <= spec.stopWithin + 1e-6;
  }
  if (const RunEvent* e = log.first(RunEventKind::PoweredOff)) j["powered_off_time_s"] = e->time;
  return j;
}

nlohmann::json vec3Json(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

std::string segmentText(const SegmentRef& s) { return anthropometry::segmentName(s.kind, s.side); }

/// One push or gust: what it was (its impulse from its pulse, force_pulse.h), the hand estimate of
/// the speed change it gives the whole system (J / total mass), and the response the monitor measured.
nlohmann::json forceJson(const ExternalForceSpec& f, const AppliedForce& a, const DisturbanceResponse& r,
                         double totalMass) {
  const double deg = units::kDegreesPerRadian;
  nlohmann::json j = {{"key", f.key},
                      {"kind", std::string(nameOf(f.kind))},
                      {"segment", segmentText(f.segment)},
                      {"point_m", vec3Json(a.station)},
                      {"force_N", f.pulse.magnitude},
                      {"start_s", f.pulse.start},
                      {"rise_s", f.pulse.rise},
                      {"hold_s", f.pulse.hold},
                      {"fall_s", f.pulse.fall},
                      {"end_s", f.pulse.end()},
                      {"impulse_N_s", f.pulse.impulse()},
                      {"direction", vec3Json(r.direction)},
                      {"hand_estimate_speed_change_m_per_s", f.pulse.impulse() / totalMass}};
  if (!r.observed) return j;
  j["response"] = {{"window_end_s", r.lastTime},
                   {"peak_pitch_change_deg", r.peakPitch * deg},
                   {"peak_pitch_time_s", r.peakPitchTime},
                   {"peak_speed_change_m_per_s", r.peakSpeedChange},
                   {"travel_m", r.travel},
                   {"travel_time_s", r.travelTime},
                   {"final_offset_m", r.finalOffset},
                   {"settled", settled(r, f)},
                   {"settle_speed_m_per_s", f.settleSpeed},
                   {"settle_pitch_deg", f.settlePitch * deg}};
  if (settled(r, f)) j["response"]["settling_time_s"] = r.lastUnsettled - r.start;
  return j;
}

nlohmann::json disturbancesJson(const PreparedRun& run) {
  const DisturbanceSpec& spec = run.scenario.disturbances;
  nlohmann::json forces = nlohmann::json::array();
  if (const ExternalForces* applied = run.model.disturbances.forces)
    for (std::size_t k = 0; k < spec.forces.size(); ++k)
      forces.push_back(forceJson(spec.forces[k], applied->applied()[k], run.disturbanceResponses[k], run.totalMass));
  nlohmann::json payloads = nlohmann::json::array();
  for (const PayloadSpec& p : spec.payloads)
    payloads.push_back({{"key", p.key},
                        {"mass_kg", p.mass},
                        {"attached_to", p.mount == PayloadMount::Segment ? segmentText(p.segment)
                                                                         : std::string(nameOf(p.mount))},
                        {"position_m", {p.position[0], p.position[1], p.position[2]}}});
  return {{"forces", forces},
          {"payloads", payloads},
          {"payload_mass_kg", run.model.disturbances.payloadMass},
          {"total_mass_kg", run.totalMass}};
}

}  // namespace

nlohmann::json summaryOf(const PreparedRun& run, const SimulatedRun& result, double wall,
                         const SimTK::Integrator& integ) {
  const Scenario& sc = run.scenario;
  const BuiltModel& m = run.model;
  const GainChoice& gains = run.gains;
  const PlanarParameters& planar = run.planar;
  const Recorder& recorder = *run.recorder;
  const EventLog& log = *run.log;
  const double staticForce = run.staticPlatformForce, controllerWall = run.controller->wallTime();
  const IntegratorSettings& integration = run.integration;
  const double stiffestRate = run.stiffestRate;
  const RunPeaks& p = recorder.peaks();
  nlohmann::json j;
  j["scenario"] = sc.name;
  j["description"] = sc.description;
  j["scenario_file"] = scenarioFileForSummary(sc.sourceFile);
  nlohmann::json overrides = nlohmann::json::array();
  for (const ScenarioOverride& o : sc.overrides) overrides.push_back(o.key + "=" + o.value);
  j["overrides"] = overrides;
  j["scenario_settings"] = fields::toJson(sc);  // every declared setting, in the file's keys and units
  j["status"] = std::string(nameOf(result.status));
  j["message"] = result.message;
  j["end_time_s"] = result.endTime;
  j["duration_s"] = sc.simulation.duration;
  j["subject"] = {{"height_m", sc.subject.height}, {"mass_kg", sc.subject.mass},
                  {"sex", std::string(nameOf(sc.subject.sex))}, {"table", sc.subject.table}};
  j["driver"] = {{"model", m.driver->modelName()}, {"mass_kg", m.driver->mass()},
                 {"motion", sc.driver.motionFile}, {"joint_stiffness_factor", m.jointStiffnessFactor}};
  j["vehicle"] = {{"file", sc.vehicle.file}, {"tire_set", m.tireSet}};
  if (!sc.groundFile.empty()) {
    j["ground"] = groundJson(sc.groundFile, m.ground, run.ground, result.status);
    if (run.grades) j["ground"]["grades"] = gradesJson(*run.grades, m.rig->vehicle(), run.totalMass);
  }
  j["planar_model"] = {{"M_kg", planar.bodyMass},      {"J_kgm2", planar.bodyInertia},
                       {"l_m", planar.comHeight},      {"m_kg", planar.wheelMass},
                       {"J_r_kgm2", planar.wheelInertia}, {"R_m", planar.wheelRadius}};
  j["gains"] = {{"used", rowOf(gains.used)},
                {"designed", rowOf(gains.designed)},
                {"source", gains.source},
                {"poles", complexList(sc.controller.poles)},
                {"closed_loop_eigenvalues_of_design", complexList(gains.design.closedLoopEigenvalues)}};
  if (gains.riderless) {
    const PlanarParameters& alone = gains.riderless->parameters;
    std::array<double, 4> row;
    for (int i = 0; i < 4; ++i) row[i] = gains.riderless->gains(i);
    j["gains"]["riderless"] = {{"used_after_rider_absent", rowOf(row)},
                               {"planar_model", {{"M_kg", alone.bodyMass}, {"J_kgm2", alone.bodyInertia},
                                                 {"l_m", alone.comHeight}}}};
  }
  nlohmann::json acting = nlohmann::json::array();
  for (PanicDetectorKind k : sc.safety.detectors) acting.push_back(std::string(nameOf(k)));
  nlohmann::json safety = {{"enabled", sc.safety.enabled},
                           {"detectors", acting},
                           {"force_rise_threshold_N", sc.safety.forceRiseThreshold},
                           {"pitch_limit_deg", sc.safety.pitchLimit * units::kDegreesPerRadian},
                           {"static_platform_force_N", staticForce},
                           {"peak_platform_force_rise_N", p.maxPlatformForceRise},
                           {"panic_detectors", panicDetectorsJson(*run.panic)},
                           {"triggered", false}};
  for (RunEventKind kind : kSafetyTriggers)
    if (const RunEvent* e = log.first(kind); e && !safety["triggered"].get<bool>()) {
      safety["triggered"] = true;
      safety["trigger_event"] = std::string(nameOf(kind));
      safety["trigger_time_s"] = e->time;
      safety["trigger_value"] = e->value;
    }
  if (const RunEvent* e = log.first(RunEventKind::PitchLimitShutdown)) {
    safety["shutdown"] = true;
    safety["shutdown_time_s"] = e->time;
    safety["shutdown_pitch_deg"] = e->value;
  }
  if (p.braking) {
    safety["max_abs_pitch_while_braking_deg"] = p.maxAbsPitchWhileBraking * units::kDegreesPerRadian;
    safety["max_braking_pitch_deg"] = sc.safety.maxBrakingPitch * units::kDegreesPerRadian;
    safety["braking_pitch_within_limit"] = p.maxAbsPitchWhileBraking < sc.safety.maxBrakingPitch;
  }
  if (run.stop.braking) safety.update(stopJson(run.stop, sc.safety));
  if (sc.safety.tiltBack.enabled) safety["tilt_back"] = tiltBackJson(sc.safety.tiltBack, p);
  if (sc.safety.fault.enabled) safety["fault"] = faultJson(sc.safety.fault, run.stop, log);
  j["safety"] = safety;
  nlohmann::json joints = nlohmann::json::object();
  for (const auto& [key, force] : p.maxJointForce)
    joints[key] = {{"max_force_N", force}, {"max_moment_Nm", p.maxJointMoment.at(key)}};
  nlohmann::json actuators = nlohmann::json::object();
  for (const auto& [key, torque] : p.maxActuatorTorque) actuators[key] = torque;
  // How the driver stood on the vehicle: the least each foot pressed on its load cells, the most the
  // hands carried, and the interface events (a foot that would lift or slide, a hand letting go).
  nlohmann::json contact = {{"min_foot_normal_force_N", {{"left", p.minFootNormal[0]}, {"right", p.minFootNormal[1]}}},
                            {"max_hand_load_N", p.maxHandLoad}};
  for (RunEventKind kind : {RunEventKind::FootLiftOff, RunEventKind::FootSlip, RunEventKind::GripRelease}) {
    const std::string name(nameOf(kind));
    int count = 0;
    for (const RunEvent& e : log.events()) count += e.name == name;
    contact[name + "_events"] = count;
    if (const RunEvent* e = log.first(kind)) contact["first_" + name + "_s"] = e->time;
  }
  contact["feet_stood_throughout"] = !log.first(RunEventKind::FootLiftOff) && !log.first(RunEventKind::FootSlip);
  j["driver_interface"] = contact;
  j["peaks"] = {{"max_abs_pitch_deg", p.maxAbsPitch * units::kDegreesPerRadian},
                {"max_abs_motor_torque_Nm", p.maxAbsMotorTorque},
                {"motor_saturated_fraction", p.saturatedFraction},
                {"max_abs_wheel_slip_m_s", p.maxAbsSlipSpeed},
                {"max_friction_use", p.maxFrictionUse},
                {"max_abs_yaw_deg", p.maxAbsYaw * units::kDegreesPerRadian},
                {"min_tire_load_N", p.minTireLoad},
                {"joint_loads", joints},
                {"prescribed_joint_torques_Nm", actuators}};
  if (!sc.disturbances.empty()) j["disturbances"] = disturbancesJson(run);
  j["final"] = {{"time_s", recorder.last().time}, {"x_m", recorder.last().x}, {"z_m", recorder.last().z},
                {"speed_m_s", recorder.last().speed}, {"yaw_rate_deg_s", recorder.last().yawRate * units::kDegreesPerRadian}};
  const double simulated = result.endTime;
  j["performance"] = {{"wall_time_s", wall},
                      {"simulated_s_per_wall_s", wall > 0 ? simulated / wall : 0.0},
                      {"integrator", std::string(nameOf(sc.simulation.integrator))},
                      {"step_s", integration.fixedStep},
                      {"stiffest_rate_1_s", stiffestRate},
                      {"steps", integ.getNumStepsTaken()},
                      {"steps_attempted", integ.getNumStepsAttempted()},
                      {"realizations", integ.getNumRealizations()},
                      {"projections", integ.getNumProjections()},
                      {"error_test_failures", integ.getNumErrorTestFailures()},
                      {"breakdown_s", {{"controller_events", controllerWall},
                                       {"recording", recorder.wallTime()},
                                       {"dynamics_and_integration", wall - controllerWall - recorder.wallTime()}}}};
  nlohmann::json warnings = nlohmann::json::array();
  for (const Diagnostic& d : m.warnings) warnings.push_back(d.format());
  j["warnings"] = warnings;
  return j;
}


}  // namespace ridersim

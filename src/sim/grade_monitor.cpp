#include "sim/grade_monitor.h"

#include <algorithm>
#include <cmath>

#include "core/side.h"
#include "sim/grade_statics.h"
#include "sim/run_results.h"
#include "sim/run_stages.h"

namespace ridersim::sim {

GradeClass classifyGrade(double grade) {
  if (grade > kSlopeGradeThreshold) return GradeClass::Uphill;
  if (grade < -kSlopeGradeThreshold) return GradeClass::Downhill;
  return GradeClass::Level;
}

GradeMonitor::GradeMonitor(const model::Rig& rig, double period) : SimTK::PeriodicEventHandler(period), rig_(rig) {
  record_.period = period;
}

double GradeMonitor::travelSign(const SimTK::State& s) const {
  const vehicle::VehicleModel& v = rig_.vehicle();
  const double vx = v.chassis().getBodyOriginVelocity(s)[0];
  // Below the tire's standstill speed the direction of travel is noise: take the heading instead.
  if (std::abs(vx) > v.tireLaw().spec().standstillSpeed) return vx > 0 ? 1.0 : -1.0;
  return v.chassis().getBodyRotation(s).x()[0] >= 0 ? 1.0 : -1.0;
}

void GradeMonitor::handleEvent(SimTK::State& s, SimTK::Real, bool&) const {
  const vehicle::VehicleModel& v = rig_.vehicle();
  rig_.system().realize(s, SimTK::Stage::Velocity);
  const double sign = travelSign(s);
  double xMid = 0;
  for (Side side : kBothSides) xMid += 0.5 * v.wheel(side).getBodyOriginLocation(s)[0];
  const double grade = sign * v.ground().grade(xMid);
  GradeStretch& g = record_.stretches[static_cast<int>(classifyGrade(grade))];
  ++g.samples;
  g.gradeSum += grade;
  if (std::abs(grade) > std::abs(g.steepestGrade)) g.steepestGrade = grade;
  bool saturated = false;
  for (Side side : kBothSides) {
    const int k = sideIndex(side);
    const vehicle::MotorOutput m = v.motors().output(s, side);
    const double wheelTorque = m.applied * v.gearRatio();
    const double power = m.applied * v.motors().shaftSpeed(s, side);
    g.peakAbsTorque[k] = std::max(g.peakAbsTorque[k], std::abs(wheelTorque));
    g.torqueSum[k] += sign * wheelTorque;
    g.powerSum += power;
    g.peakDrivingPower = std::max(g.peakDrivingPower, power);
    g.peakBrakingPower = std::min(g.peakBrakingPower, power);
    saturated = saturated || m.saturated();
  }
  if (saturated) ++g.saturatedSamples;
}

namespace {

/// The statics the grade report is read against, from the model's vehicle and the run's total mass
/// (payloads included): r is R less the tire's static deflection under half the whole weight.
GradeStatics gradeStaticsOf(const vehicle::VehicleModel& v, double totalMass) {
  const double weight = totalMass * v.spec().gravity, R = v.spec().wheel.radius;
  return {weight, R - v.tireLaw().staticDeflection(weight / 2), R, v.tireLaw().spec().rollingResistance};
}

GradeStretchResult stretchResultOf(const GradeStretch& g, double period, const DriveLimits& drive,
                                   const GradeStatics& statics) {
  GradeStretchResult r{g.samples, g.samples * period, {}};
  if (g.samples == 0) return r;
  const double n = g.samples, meanGrade = g.gradeSum / n;
  GradeStretchFigures f;
  f.steepestGrade = g.steepestGrade;
  f.meanGrade = meanGrade;
  for (Side side : kBothSides) {
    const int k = sideIndex(side);
    f.wheels[sideName(side)] = {g.peakAbsTorque[k], g.peakAbsTorque[k] / drive.peakTorque,
                                g.peakAbsTorque[k] / drive.ratedTorque, g.torqueSum[k] / n};
  }
  f.meanWheelTorque = (g.torqueSum[0] + g.torqueSum[1]) / (2 * n);
  f.staticsTorqueAtMean = statics.torqueOn(meanGrade) / 2;
  f.staticsTorqueAtSteepest = statics.torqueOn(g.steepestGrade) / 2;
  f.meanMotorPower = g.powerSum / (2 * n);
  f.peakDrivingPower = g.peakDrivingPower;
  f.peakDrivingShare = g.peakDrivingPower / drive.ratedPower;
  f.peakBrakingPower = g.peakBrakingPower;
  f.peakBrakingShare = -g.peakBrakingPower / drive.ratedPower;
  f.saturatedFraction = g.saturatedSamples / n;
  r.figures = f;
  return r;
}

}  // namespace

GradesResult gradesResultOf(const GradeRecord& record, const vehicle::VehicleModel& v, double totalMass) {
  const vehicle::MotorSpec& motor = v.spec().motor;
  const GradeStatics statics = gradeStaticsOf(v, totalMass);
  GradesResult r;
  r.drive = {motor.peakTorque * v.gearRatio(), motor.ratedTorque * v.gearRatio(), motor.ratedPower};
  // What the tire set's grip holds (a friction zone's may differ), for when the drive is not the
  // limit: the contacts carry the weight's component along the slope, W·sin(beta), on the normal load
  // W·cos(beta), so tan(beta) <= mu_s (the rolling resistance is a moment about the axle, not a
  // contact force).
  r.statics = {statics.weight, statics.wheelRadius, statics.loadedRadius, statics.rollingResistance,
               statics.steepestGrade(2 * r.drive.ratedTorque), statics.steepestGrade(2 * r.drive.peakTorque),
               v.tireLaw().spec().muStatic};
  r.uphill = stretchResultOf(record.of(GradeClass::Uphill), record.period, r.drive, statics);
  r.downhill = stretchResultOf(record.of(GradeClass::Downhill), record.period, r.drive, statics);
  r.level = stretchResultOf(record.of(GradeClass::Level), record.period, r.drive, statics);
  return r;
}

void GradeMonitor::writeResults(RunResults& results, const PreparedRun& run, RunStatus) const {
  if (results.ground) results.ground->grades = gradesResultOf(record_, rig_.vehicle(), run.totalMass);
}

}  // namespace ridersim::sim

#pragma once
// GradeMonitor: what the motors did on the ground's grades, at the controller's samples, for the
// summary (issue 15: the drive's limits uphill, its braking downhill). Each sample is classed by the
// grade under the vehicle (the profile's dH/dx at the midpoint of the wheel centres, taken in the
// direction of travel) as uphill, downhill or level, and each class keeps how long the vehicle was on
// it, the wheel torques, the motors' mechanical power and saturation, and the steepest grade met.
//
// Signs are those of the direction of travel, so that uphill is uphill whichever way the vehicle
// rolls: a grade and a wheel torque are multiplied by the sign of the forward speed (at rest: of the
// way the chassis faces). A motor's power (applied torque × shaft speed relative to the chassis, the
// same as wheel torque × wheel spin relative to the chassis) is positive driving, negative braking.

#include <array>
#include <map>
#include <optional>
#include <string>

#include "core/fields.h"
#include "core/simbody.h"
#include "model/rig.h"
#include "sim/run_monitor.h"

namespace ridersim::sim {

/// |grade| above which a sample is on a slope [-]: 0.5 %, below a road's usual drainage camber.
inline constexpr double kSlopeGradeThreshold = 0.005;

enum class GradeClass { Uphill = 0, Downhill = 1, Level = 2 };
inline constexpr std::array<GradeClass, 3> kGradeClasses{GradeClass::Uphill, GradeClass::Downhill,
                                                         GradeClass::Level};

/// The samples of one class.
struct GradeStretch {
  int samples = 0;
  int saturatedSamples = 0;                ///< a motor at a limit
  double steepestGrade = 0;                ///< the largest |grade| met, with its sign [-]
  double gradeSum = 0;                     ///< [-], for the mean
  std::array<double, 2> peakAbsTorque{};   ///< per wheel (kBothSides order) [N·m]
  std::array<double, 2> torqueSum{};       ///< per wheel, in the direction of travel [N·m]
  double powerSum = 0;                     ///< both motors' power summed [W]
  double peakDrivingPower = 0;             ///< the largest power of a motor, >= 0 [W]
  double peakBrakingPower = 0;             ///< the most negative power of a motor, <= 0 [W]
};

/// Every class's samples, and the sampling period that turns a count into a time.
struct GradeRecord {
  double period = 0;  ///< [s]
  std::array<GradeStretch, 3> stretches;
  const GradeStretch& of(GradeClass c) const { return stretches[static_cast<int>(c)]; }
};

/// The class of a grade in the direction of travel.
GradeClass classifyGrade(double grade);

/// One wheel's torques on a class of grade, against the drive's limits.
struct WheelTorques {
  double peakAbs = 0, shareOfPeak = 0, shareOfRated = 0, mean = 0;

  template <class V>
  void fields(V& v) {
    v.number({"peak_abs_torque_Nm", "the largest |wheel torque|"}, peakAbs);
    v.number({"share_of_peak_torque", "of the drive's peak torque at the wheel"}, shareOfPeak);
    v.number({"share_of_rated_torque", "of the drive's rated torque at the wheel"}, shareOfRated);
    v.number({"mean_torque_Nm", "in the direction of travel"}, mean);
  }
};

/// What the motors did on a class of grade that had samples, and the statics' torque to compare with.
struct GradeStretchFigures {
  double steepestGrade = 0, meanGrade = 0;   ///< [-]
  std::map<std::string, WheelTorques> wheels;  ///< by side
  double meanWheelTorque = 0, staticsTorqueAtMean = 0, staticsTorqueAtSteepest = 0;
  double meanMotorPower = 0, peakDrivingPower = 0, peakDrivingShare = 0, peakBrakingPower = 0, peakBrakingShare = 0;
  double saturatedFraction = 0;

  template <class V>
  void fields(V& v) {
    v.number(fields::Info{"steepest_grade_percent", "the steepest grade met, with its sign"}.out("%", 100),
             steepestGrade);
    v.number(fields::Info{"mean_grade_percent", "the mean grade"}.out("%", 100), meanGrade);
    v.sectionMap({"wheels", "per wheel"}, wheels);
    v.number({"mean_wheel_torque_Nm", "both wheels' mean torque"}, meanWheelTorque);
    v.number({"statics_wheel_torque_at_mean_grade_Nm", "a wheel's torque the statics give at the mean grade"},
             staticsTorqueAtMean);
    v.number({"statics_wheel_torque_at_steepest_grade_Nm", "... at the steepest grade"}, staticsTorqueAtSteepest);
    v.number({"mean_motor_power_W", "a motor's mean mechanical power"}, meanMotorPower);
    v.number({"peak_driving_power_W", "the largest power of a motor"}, peakDrivingPower);
    v.number({"peak_driving_power_share_of_rated_power", "... of the rated power"}, peakDrivingShare);
    v.number({"peak_braking_power_W", "the most negative power of a motor"}, peakBrakingPower);
    // The magnitude: a share of the rating, whichever way the power flows.
    v.number({"peak_braking_power_share_of_rated_power", "|braking power| of the rated power"}, peakBrakingShare);
    v.number({"motor_saturated_fraction", "share of samples with a motor at a limit"}, saturatedFraction);
  }
};

struct GradeStretchResult {
  int samples = 0;
  double time = 0;  ///< [s]
  std::optional<GradeStretchFigures> figures;  ///< empty: no sample

  template <class V>
  void fields(V& v) {
    v.integer({"samples", "controller samples on this class of grade"}, samples);
    v.number({"time_s", "time on it"}, time);
    v.optionalGroup({"figures", "the torques and powers, when there were samples"}, figures);
  }
};

/// What the drive can give at a wheel (a motor's limits through the gear).
struct DriveLimits {
  double peakTorque = 0, ratedTorque = 0, ratedPower = 0;

  template <class V>
  void fields(V& v) {
    v.number({"peak_torque_at_wheel_Nm", "a motor's peak torque through the gear"}, peakTorque);
    v.number({"rated_torque_at_wheel_Nm", "a motor's rated torque through the gear"}, ratedTorque);
    v.number({"rated_power_W", "a motor's rated power"}, ratedPower);
  }
};

/// The statics' parameters and the steepest grades they say both wheels hold with the drive's torques.
struct GradeStaticsResult {
  double weight = 0, wheelRadius = 0, loadedRadius = 0, rollingResistance = 0;
  std::optional<double> steepestAtRated, steepestAtPeak;  ///< empty: no limit
  double steepestAtFriction = 0;

  template <class V>
  void fields(V& v) {
    v.number({"weight_N", "the whole weight, payloads included"}, weight);
    v.number({"wheel_radius_m", "R"}, wheelRadius);
    v.number({"loaded_radius_m", "R less the tire's static deflection under half the weight"}, loadedRadius);
    v.number({"rolling_resistance", "the tire set's coefficient"}, rollingResistance);
    v.optionalNumber(
        fields::Info{"steepest_grade_at_rated_torque_percent", "both wheels at rated torque"}.out("%", 100),
        steepestAtRated);
    v.optionalNumber(fields::Info{"steepest_grade_at_peak_torque_percent", "both wheels at peak torque"}.out("%", 100),
                     steepestAtPeak);
    v.number(fields::Info{"steepest_grade_at_static_friction_percent", "what the tire set's grip holds"}.out("%", 100),
             steepestAtFriction);
  }
};

/// summary.json's ground.grades.
struct GradesResult {
  double threshold = kSlopeGradeThreshold;
  DriveLimits drive;
  GradeStaticsResult statics;
  GradeStretchResult uphill, downhill, level;

  template <class V>
  void fields(V& v) {
    v.number(fields::Info{"threshold_percent", "|grade| above which a sample is on a slope"}.out("%", 100), threshold);
    v.section({"drive", "the drive's limits at a wheel"}, drive);
    v.section({"statics", "the statics the grades are read against"}, statics);
    v.section({"uphill", "samples going up"}, uphill);
    v.section({"downhill", "samples going down"}, downhill);
    v.section({"level", "samples on the level"}, level);
  }
};

/// The grades' result of a run on `vehicle`, of `totalMass` (payloads included) [kg].
GradesResult gradesResultOf(const GradeRecord& record, const vehicle::VehicleModel& vehicle, double totalMass);

class GradeMonitor : public SimTK::PeriodicEventHandler, public RunMonitor {
 public:
  /// Samples every `period`.
  GradeMonitor(const model::Rig& rig, double period);
  void handleEvent(SimTK::State& state, SimTK::Real accuracy, bool& shouldTerminate) const override;
  const GradeRecord& record() const { return record_; }
  /// ground.grades, against the drive's limits and the run's total mass.
  void writeResults(RunResults& results, const PreparedRun& run, RunStatus status) const override;

 private:
  /// +1 travelling (or, at rest, facing) toward +x, -1 toward -x.
  double travelSign(const SimTK::State& state) const;

  const model::Rig& rig_;
  mutable GradeRecord record_;
};

}  // namespace ridersim::sim

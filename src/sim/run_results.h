#pragma once
// What a run gives, as summary.json holds it: one struct per section, each declaring its fields once
// (core/fields.h: key, meaning, output unit), composed into RunResults. summary.json is
// `fields::toJson(results)`, and a study's columns (study/run_row.h) read the same declarations.
//
// A new result is a field in the struct of the monitor or subsystem that measures it. A new monitor
// (sim/run_monitor.h) fills its section in its own writeResults(): it is its header, its source, the
// line in sim/prepare_run.cpp that adds it, and, for a section of its own, one section line below.

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/run_event_kind.h"
#include "core/fields.h"
#include "core/units.h"
#include "model/integrator_settings.h"
#include "sim/disturbance_monitor.h"
#include "sim/gain_source.h"
#include "sim/grade_monitor.h"
#include "sim/ground_monitor.h"
#include "sim/homologation_monitor.h"
#include "sim/run_status.h"
#include "sim/safety_results.h"

namespace ridersim::sim {

struct SubjectResult {
  double height = 0, mass = 0;
  std::string sex, table;
  template <class V>
  void fields(V& v) {
    v.number({"height_m", "the subject's height"}, height);
    v.number({"mass_kg", "the subject's mass"}, mass);
    v.text({"sex", "the subject's sex"}, sex);
    v.text({"table", "the anthropometric table"}, table);
  }
};

/// One segment of the subject's driver, as scaled (anthropometry/segment.h).
struct SegmentResult {
  double mass = 0;
  std::array<double, 3> com{}, inertia{};
  template <class V>
  void fields(V& v) {
    v.number({"mass_kg", "its mass"}, mass);
    v.value(fields::Info{"com_m", "its centre of mass in the segment frame (origin at the proximal joint centre)"}, com);
    v.value(fields::Info{"inertia_kgm2", "its principal moments about the centre of mass, along the segment axes"},
            inertia);
  }
};

struct DriverResult {
  std::string model, motion;
  double mass = 0, jointStiffnessFactor = 1;
  std::map<std::string, SegmentResult> segments;  ///< by segment name ("L_Thigh")
  template <class V>
  void fields(V& v) {
    v.text({"model", "the driver model"}, model);
    v.number(fields::Info{"mass_kg", "the driver model's mass"}.column(50, "driver_mass_kg"), mass);
    v.text({"motion", "the motion file"}, motion);
    v.number({"joint_stiffness_factor", "on the passive joint stiffnesses"}, jointStiffnessFactor);
    v.sectionMap({"segments", "the subject's segments, as scaled: mass, centre of mass, inertia"}, segments);
  }
};

struct VehicleResult {
  std::string file, tireSet;
  template <class V>
  void fields(V& v) {
    v.text({"file", "the vehicle file"}, file);
    v.text({"tire_set", "the tire set in use"}, tireSet);
  }
};

struct GroundResult {
  std::string file, name;
  std::vector<FeatureResult> features;  ///< one per step and pothole
  std::optional<GradesResult> grades;   ///< empty on flat ground
  template <class V>
  void fields(V& v) {
    v.text({"file", "the ground file"}, file);
    v.text({"name", "the ground's name"}, name);
    v.sections(fields::Info{"features", "each step and pothole and how the vehicle met it"}.columns(80, "obstacle_"),
               features);
    v.optionalSection(fields::Info{"grades", "what the motors did on the grades"}.orAbsent(), grades);
  }
};

/// The lumped planar body the gains are designed on (control/planar_model.h).
struct LumpedBody {
  double M = 0, J = 0, l = 0;
  template <class V>
  void fields(V& v) {
    v.number({"M_kg", "the lumped body's mass"}, M);
    v.number({"J_kgm2", "its pitch inertia about its centre of mass"}, J);
    v.number({"l_m", "its centre of mass's height over the axle"}, l);
  }
};

struct PlanarResult {
  LumpedBody body;
  double m = 0, Jr = 0, R = 0;
  template <class V>
  void fields(V& v) {
    body.fields(v);
    v.number({"m_kg", "the wheels' mass"}, m);
    v.number({"J_r_kgm2", "the wheels' inertia, rotors through the gear included"}, Jr);
    v.number({"R_m", "the wheel radius"}, R);
  }
};

using Row4 = std::array<double, 4>;
using ComplexList = std::vector<std::array<double, 2>>;  ///< [real, imaginary] pairs

struct RiderlessResult {
  Row4 used{};
  LumpedBody planar;
  template <class V>
  void fields(V& v) {
    v.value({"used_after_rider_absent", "the gains once the rider is gone"}, used);
    v.section({"planar_model", "the vehicle alone"}, planar);
  }
};

/// The product controller's yaw loop as designed at the start (control/yaw_loop.h).
struct YawLoopResult {
  double yawInertia = 0, effectiveInertia = 0, rateGain = 0, headingGain = 0;
  double tippingAcceleration = 0;
  template <class V>
  void fields(V& v) {
    v.number({"yaw_inertia_kgm2", "everything, rider included, about the vertical through the mass centre"}, yawInertia);
    v.number({"effective_inertia_kgm2", "with the wheels' spin a yaw rate turns"}, effectiveInertia);
    v.number({"rate_gain_Nm_s_per_rad", "K_r, differential torque per yaw-rate error"}, rateGain);
    v.number({"heading_gain_Nm_per_rad", "K_psi, differential torque per heading error"}, headingGain);
    v.number({"tipping_acceleration_m_per_s2", "g·(b/2)/h, the lateral acceleration that tips the vehicle over its "
              "outer wheel (h the mass centre above the ground); the roll-over cap's limit"}, tippingAcceleration);
  }
};

struct GainsResult {
  Row4 used{}, designed{};
  GainSource source = GainSource::Design;
  ComplexList poles, closedLoop;
  std::optional<RiderlessResult> riderless;
  std::optional<YawLoopResult> yawLoop;
  template <class V>
  void fields(V& v) {
    v.value({"used", "the gains the controller used"}, used);
    v.value({"designed", "the gains pole placement gives"}, designed);
    v.choice({"source", "where the used gains come from"}, source);
    v.value({"poles", "the poles asked for"}, poles);
    v.value({"closed_loop_eigenvalues_of_design", "the design's closed-loop eigenvalues"}, closedLoop);
    v.optionalSection(fields::Info{"riderless", "the design on the vehicle alone"}.orAbsent(), riderless);
    v.optionalSection(fields::Info{"yaw_loop", "the product controller's yaw loop"}.orAbsent(), yawLoop);
  }
};

struct FeetLoads {
  double left = 0, right = 0;
  template <class V>
  void fields(V& v) {
    v.number({"left", "the left foot"}, left);
    v.number({"right", "the right foot"}, right);
  }
};

/// How often an interface event happened and when first.
struct InterfaceEvents {
  RunEventKind kind;
  int count = 0;
  std::optional<double> first;
  template <class V>
  void fields(V& v) {
    const std::string name(nameOf(kind));
    v.integer({name + "_events", "how many " + name + " events"}, count);
    v.optionalNumber(fields::Info{"first_" + name + "_s", "the first one's time"}.orAbsent(), first);
  }
};

/// How the driver stood on the vehicle: the least each foot pressed on its load cells, the most the
/// hands carried, and the interface events (a foot that would lift or slide, a hand letting go).
struct DriverInterfaceResult {
  FeetLoads minFootNormal;
  double maxHandLoad = 0;
  std::optional<double> maxHandLoadShare;  ///< of the driver's weight; empty: a driver without mass
  std::array<InterfaceEvents, 3> events{
      {{RunEventKind::FootLiftOff, 0, {}}, {RunEventKind::FootSlip, 0, {}}, {RunEventKind::GripRelease, 0, {}}}};
  bool feetStoodThroughout = true;
  template <class V>
  void fields(V& v) {
    v.section({"min_foot_normal_force_N", "the least load-cell normal force per foot"}, minFootNormal);
    v.number({"max_hand_load_N", "|both hands' force on the handlebar|"}, maxHandLoad);
    v.optionalNumber(fields::Info{"max_hand_load_share_bw", "... as a share of the driver model's weight"}.column(60),
                     maxHandLoadShare);
    for (InterfaceEvents& e : events) e.fields(v);
    v.flag({"feet_stood_throughout", "no foot lifted or slipped"}, feetStoodThroughout);
  }
};

struct JointLoadPeak {
  double force = 0, moment = 0;
  template <class V>
  void fields(V& v) {
    v.number({"max_force_N", "the largest |reaction force|"}, force);
    v.number({"max_moment_Nm", "the largest |reaction moment|"}, moment);
  }
};

/// The larger of a joint's two sides (or the joint itself when unpaired); empty: no such joint.
struct JointPeak {
  std::optional<double> force, moment;
  template <class V>
  void fields(V& v) {
    v.optionalNumber(fields::Info{"max_force_N", "the largest |reaction force|"}.column(0, "force_N"), force);
    v.optionalNumber(fields::Info{"max_moment_Nm", "the largest |reaction moment|"}.column(0, "moment_Nm"), moment);
  }
};

using JointPeaks = std::vector<std::pair<std::string, JointPeak>>;

/// The joints whose peaks a study compares, both sides taken together, in the order of its columns.
inline JointPeaks mainJointSlots() {
  JointPeaks out;
  for (const char* joint : {"ankle", "knee", "hip", "shoulder", "elbow", "neck"}) out.push_back({joint, {}});
  return out;
}

struct ContactForcePeak {
  double force = 0, share = 0;
  template <class V>
  void fields(V& v) {
    v.number({"max_N", "the largest |contact force|"}, force);
    v.number({"max_bw", "... in body weights"}, share);
  }
};

/// The knee, hip and ankle contact forces (outputs.contact_forces, muscle/joint_contact.h).
struct ContactForceResult {
  std::map<std::string, ContactForcePeak> joints;  ///< by "<joint>_<side>"
  std::optional<double> knee, hip, ankle;          ///< [body weights] the larger side
  double maxReserve = 0;                           ///< [N·m]
  int unsolvedLegs = 0;  ///< a leg at a sample whose optimization stopped before meeting the net moments
  template <class V>
  void fields(V& v) {
    v.sectionMap({"joints", "per joint and side"}, joints);
    v.optionalNumber(fields::Info{"max_knee_bw", "the largest knee contact force, either side"}.column(150, "max_knee_contact_bw"), knee);
    v.optionalNumber(fields::Info{"max_hip_bw", "... hip"}.column(150, "max_hip_contact_bw"), hip);
    v.optionalNumber(fields::Info{"max_ankle_bw", "... ankle"}.column(150, "max_ankle_contact_bw"), ankle);
    v.number(fields::Info{"max_reserve_moment_Nm", "the largest moment the muscles could not give (reserve actuators)"}
                 .column(150, "max_reserve_moment_Nm"),
             maxReserve);
    v.integer(fields::Info{"unsolved_leg_samples", "legs × samples where the optimization did not meet the net moments "
                                                   "(0 in a sound run: the reserves take what the muscles cannot)"}
                  .column(150, "contact_unsolved_leg_samples"),
              unsolvedLegs);
  }
};

struct PeaksResult {
  double maxAbsPitch = 0, maxAbsMotorTorque = 0, maxAbsWheelTorque = 0, maxAbsTotalWheelTorque = 0;
  double saturatedFraction = 0, maxAbsSlipSpeed = 0;
  double maxFrictionUse = 0, maxAbsYaw = 0, minTireLoad = 0;
  std::map<std::string, JointLoadPeak> jointLoads;       ///< by "<joint>_<side>" or "<joint>"
  std::map<std::string, double> prescribedJointTorques;  ///< [N·m] by actuated joint
  JointPeaks mainJoints = mainJointSlots();
  std::optional<ContactForceResult> contactForces;  ///< with outputs.contact_forces
  template <class V>
  void fields(V& v) {
    v.number(fields::Info{"max_abs_pitch_deg", "the largest |chassis pitch|"}
                 .out("deg", units::kDegreesPerRadian)
                 .column(20),
             maxAbsPitch);
    v.number(fields::Info{"max_abs_motor_torque_Nm", "applied, at the shaft"}.column(40), maxAbsMotorTorque);
    // The gear is ideal (a kinematic coupling, no losses): the wheel gets N times the shaft's torque.
    v.number(fields::Info{"max_abs_wheel_torque_Nm", "at a wheel, the motor torque × the gear ratio"}.column(40),
             maxAbsWheelTorque);
    v.number(fields::Info{"max_abs_total_wheel_torque_Nm", "both wheels' torque summed at a sample"}.column(40),
             maxAbsTotalWheelTorque);
    v.number(fields::Info{"motor_saturated_fraction", "share of samples with a motor saturated"}.column(40),
             saturatedFraction);
    v.number(fields::Info{"min_tire_load_N", "the least tire load"}.column(40), minTireLoad);
    v.number(fields::Info{"max_friction_use", "of a wheel's grip"}.column(70), maxFrictionUse);
    v.number(fields::Info{"max_abs_yaw_deg", "heading away from the start's"}
                 .out("deg", units::kDegreesPerRadian)
                 .column(70),
             maxAbsYaw);
    v.number(fields::Info{"max_abs_wheel_slip_m_s", "the largest |slip speed|"}.column(70, "max_abs_wheel_slip_m_per_s"),
             maxAbsSlipSpeed);
    v.sectionMap({"joint_loads", "per joint and side"}, jointLoads);
    v.sectionMap(fields::Info{"main_joints", "per joint, both sides together"}.columns(110, "max_"), mainJoints);
    v.value({"prescribed_joint_torques_Nm", "the largest |torque| per actuated joint"}, prescribedJointTorques);
    v.optionalSection(fields::Info{"contact_forces", "the legs' joint contact forces (outputs.contact_forces)"}.orAbsent(),
                      contactForces);
  }
};

struct FinalResult {
  double time = 0, x = 0, z = 0, speed = 0, yawRate = 0;
  template <class V>
  void fields(V& v) {
    v.number({"time_s", "the last sample's time"}, time);
    v.number({"x_m", "axle midpoint on the ground"}, x);
    v.number({"z_m", "axle midpoint on the ground"}, z);
    v.number({"speed_m_s", "forward speed"}, speed);
    v.number(fields::Info{"yaw_rate_deg_s", "yaw rate"}.out("deg/s", units::kDegreesPerRadian), yawRate);
  }
};

struct WallBreakdown {
  double controller = 0, recording = 0, dynamics = 0;
  template <class V>
  void fields(V& v) {
    v.number({"controller_events", "in the controller's events"}, controller);
    v.number({"recording", "in the recorder"}, recording);
    v.number({"dynamics_and_integration", "the rest"}, dynamics);
  }
};

struct PerformanceResult {
  double wallTime = 0, speed = 0, step = 0, stiffestRate = 0;
  model::IntegratorKind integrator = model::IntegratorKind::SemiExplicitEuler2;
  int steps = 0, attempted = 0, realizations = 0, projections = 0, errorTestFailures = 0;
  WallBreakdown breakdown;
  template <class V>
  void fields(V& v) {
    v.number({"wall_time_s", "the whole run's wall time"}, wallTime);
    v.number({"simulated_s_per_wall_s", "simulated time per wall time"}, speed);
    v.choice({"integrator", "the integrator"}, integrator);
    v.number({"step_s", "its fixed step (0: automatic)"}, step);
    v.number({"stiffest_rate_1_s", "for the automatic step"}, stiffestRate);
    v.integer({"steps", "steps taken"}, steps);
    v.integer({"steps_attempted", "steps attempted"}, attempted);
    v.integer({"realizations", "realizations"}, realizations);
    v.integer({"projections", "projections"}, projections);
    v.integer({"error_test_failures", "error test failures"}, errorTestFailures);
    v.section({"breakdown_s", "where the wall time went"}, breakdown);
  }
};

/// summary.json, but for the lists of files and pictures that writeRun() adds.
struct RunResults {
  std::string scenario, description, scenarioFile, message;
  std::vector<std::string> overrides;  ///< "key=value"
  RunStatus status = RunStatus::Complete;
  double endTime = 0, duration = 0;
  SubjectResult subject;
  DriverResult driver;
  VehicleResult vehicle;
  std::optional<GroundResult> ground;
  PlanarResult planar;
  GainsResult gains;
  SafetyResult safety;
  DriverInterfaceResult driverInterface;
  PeaksResult peaks;
  std::optional<DisturbancesResult> disturbances;
  std::optional<HomologationResult> homologation;
  FinalResult final;
  PerformanceResult performance;
  std::vector<std::string> warnings;

  template <class V>
  void fields(V& v) {
    v.text({"scenario", "the scenario's name"}, scenario);
    v.text({"description", "the scenario's description"}, description);
    v.text({"scenario_file", "the scenario file, absolute"}, scenarioFile);
    v.value({"overrides", "the --set overrides, key=value"}, overrides);
    v.choice({"status", "how the run ended"}, status);
    v.text({"message", "why, for a run that did not complete"}, message);
    v.number({"end_time_s", "simulated time reached"}, endTime);
    v.number({"duration_s", "the scenario's duration"}, duration);
    v.section({"subject", "the subject"}, subject);
    v.section({"driver", "the driver model"}, driver);
    v.section({"vehicle", "the vehicle"}, vehicle);
    v.optionalSection(fields::Info{"ground", "the ground, when the scenario names one"}.orAbsent(), ground);
    v.section({"planar_model", "the planar model the gains are designed on"}, planar);
    v.section({"gains", "the balance controller's gains"}, gains);
    v.section({"safety", "the safety detector, its modes and the stop"}, safety);
    v.section({"driver_interface", "how the driver stood on the vehicle"}, driverInterface);
    v.section({"peaks", "the run's peaks"}, peaks);
    v.optionalSection(fields::Info{"disturbances", "pushes, gusts and payloads"}.orAbsent(), disturbances);
    v.optionalSection(fields::Info{"homologation", "the type-approval verdict, when the scenario asks for one"}
                          .orAbsent().columns(130, "homologation_"),
                      homologation);
    v.section({"final", "the last sample"}, final);
    v.section({"performance", "how fast it ran"}, performance);
    v.value({"warnings", "from the files read on the way"}, warnings);
  }
};

}  // namespace ridersim::sim

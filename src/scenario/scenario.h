#pragma once
// Scenario: one runnable case (scenarios/*.yaml), parsed, validated and converted to SI.
//
// It names the subject, the vehicle file, the driver's motion file, the set-point, the controller,
// the safety detector, the simulation settings and the outputs. Paths are resolved relative to the
// scenario file. Nothing here knows about Simbody: the model stage reads a Scenario.
//
// Every optional value holds its default here, as a member initialiser in SI units, and nowhere else:
// the loader starts from a default-constructed struct and keeps a member when its key is absent, so a
// Scenario built in C++ runs with the same settings as a file that leaves them out. Values a file
// must give (the subject's height and mass, the duration, the files) have no meaningful default and
// stay zero or empty.

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "control/controller_design.h"
#include "core/diagnostics.h"
#include "control/panic_detectors.h"
#include "control/pole_placement.h"
#include "control/reference_profile.h"
#include "control/safety_action.h"
#include "control/speed_setpoint.h"
#include "core/units.h"
#include "driver/step_off_spec.h"
#include "model/disturbance_spec.h"
#include "model/driver_kind.h"
#include "model/integrator_kind.h"
#include "vehicle/gear_constraint.h"

namespace ridersim {

/// The person on the vehicle (validated further by the anthropometry stage).
struct SubjectSpec {
  double height = 0;             ///< [m], required
  double mass = 0;               ///< [kg], required
  std::string sex = "male";      ///< "male" | "female"
  std::string table = "winter";  ///< "winter" | "zatsiorsky" | "deleva" | "paper"
};

struct DriverSpec {
  DriverKind model = DriverKind::Segmented;  ///< Rigid: the driver's segments welded together onto the chassis
  std::string motionFile;          ///< prescribed elbow/hip/knee motion (segmented only)
  std::string postureFile;         ///< reference posture on the vehicle (bodies/driver-posture.yaml)
  std::string jointsFile;          ///< passive joint properties (bodies/driver-joints.yaml)
  std::string interfaceFile;       ///< grips and feet (bodies/driver-interface.yaml)
  /// Share of body weight both hands exert on the handlebar standing still, down and forward; empty:
  /// the interface file's.
  std::optional<double> handLoadDown, handLoadForward;
  double stiffnessScale = 1.0;     ///< times every joint, sway and grip stiffness of the files
  double dampingScale = 1.0;       ///< times every joint, sway and grip damping of the files
  /// The rider steps off at a time (`driver.step_off`); empty: stays on, with welded feet.
  std::optional<driver::StepOffSpec> stepOff;
};

struct VehicleChoice {
  std::string file;     ///< vehicle YAML
  std::string tireSet;  ///< empty: the file's default set
};

struct SetpointSpec {
  bool driverAssigned = false;
  ReferenceProfile speed;          ///< [m/s], external profile
  DriverLeanSetpoint lean;         ///< driver-assigned parameters
  double initialSpeed = 0;         ///< [m/s] speed the run starts with
  ReferenceProfile yawRate;        ///< [rad/s], zero unless given
};

/// Sensor imperfections the controller sees (all zero: ideal sensors).
struct SensorNoiseSpec {
  /// Motor-shaft encoder resolution, replacing the vehicle file's; 0 = ideal; empty = the file's.
  std::optional<int> encoderCountsPerRev;
  double pitchNoise = 0;        ///< IMU pitch noise, standard deviation [rad]
  double rateNoise = 0;         ///< IMU rate noise, standard deviation [rad/s]
  double pitchBias = 0;         ///< constant IMU pitch bias [rad]
  unsigned seed = 1;            ///< noise generator seed (fixed: runs are reproducible)
};

struct ControllerSpec {
  double rate = 1000;                         ///< sampling rate [Hz]
  std::optional<std::array<double, 4>> gains; ///< given gains; empty = designed at start-up
  std::vector<Pole> poles = paperPoles();     ///< design poles [1/s]: the paper's -5±1.02i, -10±2.03i
  bool includeRotorInertia = false;           ///< design on J_r + reflected rotor inertia
  double yawGain = 120;                       ///< differential torque per yaw-rate error [N·m·s/rad]
  SensorNoiseSpec sensors;
};

/// The backward and forward pitch beyond which the motors shut down (control/pitch_limit_shutdown.h).
struct PitchShutdownSpec {
  bool enabled = true;
  double backward = 20 * units::kDegree;  ///< [rad]
  double forward = 30 * units::kDegree;   ///< [rad]
};

/// Is anyone on the platform (control/rider_detection.h)?
struct RiderDetectionSpec {
  bool enabled = true;
  double footThreshold = 50;  ///< [N] a load cell below it reads no foot
  double warningTime = 0.2;   ///< one foot off: a warning after [s]
  double absentTime = 0.3;    ///< both off: stop after [s]
};

/// The motors near saturation: a warning, then a speed cap (control/torque_headroom.h). Off by
/// default, so that the shipped scenarios ride as before.
struct TorqueHeadroomSpec {
  bool enabled = false;
  double warningShare = 0.8;    ///< |command| / (2·N·peak) for the warning [1]
  double reductionShare = 0.9;  ///< ... for the speed reduction [1]
  double holdTime = 0.1;        ///< how long the share must be exceeded [s]
  double speedReduction = 0.5;  ///< the cap, below the speed reference at the trip [m/s]
};

/// Tilt-back over a speed limit (control/speed_limiter.h). Off by default; needs the driver's set-point.
struct TiltBackSpec {
  bool enabled = false;
  double speedLimit = 2.5;                 ///< [m/s]
  double gain = 20 * units::kDegree;       ///< tilt per speed over the limit [rad per m/s]
  double maxTilt = 8 * units::kDegree;     ///< [rad]
  double rate = 10 * units::kDegree;       ///< [rad/s]
  double integralTime = 2;                 ///< T_i of the proportional-integral law [s]
  double onsetMargin = 0.2;                ///< the tilt begins this much below the limit [m/s]
};

/// A fault the vehicle raises at a time (control/vehicle_fault.h); none unless given.
struct VehicleFaultSpec {
  bool enabled = false;
  double time = 0;                                         ///< [s]
  SafetyAction action = SafetyAction::ControlledShutdown;  ///< what the vehicle does
  double stopWithin = 5;                                   ///< controlled shutdown: at rest within [s]
  double holdAtRest = 2;                                   ///< ... held there, then the motors off [s]
  /// The braking is planned to end this much before `stopWithin`: the balanced vehicle comes to rest a
  /// little after its speed reference (0.12 s in scenario A from 1.8 m/s) [s].
  double restMargin = 0.5;
};

struct SafetySpec {
  bool enabled = true;  ///< false: no safety mode acts (the panic detectors still record)
  /// The panic detectors that brake (control/panic_detectors.h); any one of them trips. Every detector
  /// records its statistics whether it acts or not.
  std::vector<PanicDetectorKind> detectors{PanicDetectorKind::Absolute};
  double forceRiseThreshold = 150;  ///< absolute: rise of the platform force above standing [N]
  double relativeRiseThreshold = 0.20;  ///< relative: the rise as a share of the standing force [1]
  double forceRateThreshold = 1500;     ///< rate: dF/dt [N/s]
  double forceRateWindow = 0.02;        ///< rate: the finite difference's span [s]
  double forceRateDebounce = 0.03;      ///< rate: how long dF/dt must stay above its threshold [s]
  double pitchLimit = 15 * units::kDegree;       ///< |pitch| that also triggers the safety state [rad]
  double brakingDeceleration = 1.0;              ///< set-point deceleration in the safety state [m/s²]
  double maxBrakingPitch = 20 * units::kDegree;  ///< |pitch| the braking must stay below (reported) [rad]
  double stopSpeed = 0.05;          ///< |speed| below which a braked vehicle is at rest [m/s]
  double brakingRelease = 3.0;      ///< the braking's deceleration eases to zero over its last ... [s]
  double holdCheckTime = 2.0;       ///< after a stop, how long the vehicle must stay put (reported) [s]
  double holdTolerance = 0.05;      ///< ... within this distance of where it stopped [m]
  PitchShutdownSpec pitchShutdown;
  TorqueHeadroomSpec torqueHeadroom;
  RiderDetectionSpec riderDetection;
  TiltBackSpec tiltBack;
  VehicleFaultSpec fault;
};

struct SimulationSpec {
  double duration = 0;                ///< [s], required (the file's top-level duration_s)
  /// "se2" (semi-explicit Euler, 2 half steps) | "rk2" | "rk3" | "rkm" (Runge-Kutta-Merson, adaptive)
  IntegratorKind integrator = IntegratorKind::SemiExplicitEuler2;
  /// Fixed step for se2/rk2/rk3 [s]; 0 = automatic: the controller period, divided as needed to keep the
  /// stiff wheel-slip mode inside the method's stability region (see simulation.cpp).
  double step = 0;
  double accuracy = 1e-4;             ///< rkm relative accuracy
  double fallPitch = 45 * units::kDegree;  ///< |pitch| at which the vehicle has fallen [rad]
  /// Rotor-wheel coupling: "reduced" (no rotor bodies: each wheel body stands exactly for wheel and
  /// rotor, vehicle/vehicle_model.h, ReducedDrivetrain; no constraint equation), "speed" (rotor bodies
  /// and the paper's eq. 8, u_rotor = N·u_wheel) or "coordinate" (q_rotor = N·q_wheel).
  GearConstraint gear = GearConstraint::ReducedInertia;
};

struct SnapshotSpec {
  std::vector<double> times;         ///< [s]
  double every = 0;                  ///< also one every `every` seconds; 0 = none
  std::vector<std::string> views{"three-quarter"};  ///< camera views, at least one
  int width = 1280, height = 720;    ///< [px]
};

/// A frame sequence for a film of the run: one picture every `every` seconds, in one view.
struct FrameSpec {
  double every = 0;                  ///< [s]; 0 = no frames
  std::string view = "follow";       ///< camera view
  int width = 640, height = 360;     ///< [px]
};

/// A film of the run, run.mp4: one picture every 1/fps seconds from t = 0 to the end, in one view,
/// encoded by ffmpeg (report/video_encoder.h).
struct VideoSpec {
  int fps = 0;                       ///< frames per second [1/s]; 0 = no film
  std::string view = "follow";       ///< camera view
  int width = 640, height = 360;     ///< [px]; even (H.264 in yuv420p)
};

struct OutputSpec {
  double rate = 200;  ///< recording rate [Hz]
  bool plots = true;
  SnapshotSpec snapshots;
  FrameSpec frames;
  VideoSpec video;
};

/// One `--set key=value` override: a dotted key path into the scenario file and a YAML value.
struct ScenarioOverride {
  std::string key;
  std::string value;
};

struct Scenario {
  std::string name;
  std::string description;
  std::string sourceFile;
  /// The overrides applied on top of the file, in order (a run records them, so that its model can
  /// be rebuilt later, see sim/replay.h).
  std::vector<ScenarioOverride> overrides;
  SubjectSpec subject;
  DriverSpec driver;
  VehicleChoice vehicle;
  std::string groundFile;  ///< `ground`: bodies/grounds/*.yaml; empty: flat ground
  SetpointSpec setpoint;
  ControllerSpec controller;
  SafetySpec safety;
  SimulationSpec simulation;
  OutputSpec outputs;
  /// Pushes, gusts and payloads (`disturbances`, model/disturbance_spec.h); empty: none.
  DisturbanceSpec disturbances;
  /// Where the keys that checks made while the model is built derive from (subject.height_m,
  /// vehicle.file, driver.posture, controller.poles) were given: the file, line and column, or the `--set`
  /// argument. Filled by the loader; empty for a Scenario built in C++.
  std::map<std::string, Diagnostic> places;

  /// An error at the place of `key` (the scenario file, without a line, if the loader did not record it).
  Diagnostic placeOf(const std::string& key, const std::string& message) const {
    const auto it = places.find(key);
    Diagnostic d = it != places.end() ? it->second : Diagnostic{};
    if (it == places.end()) d.file = sourceFile;
    d.key = key;
    d.message = message;
    return d;
  }
};

}  // namespace ridersim

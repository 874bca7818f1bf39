#pragma once
// BalanceLaw: the vehicle's sampled state-feedback controller, as a plain function of its inputs: the
// sensor readings of one sample and the controller's memory in, the motors' torque commands, the
// updated memory and the events out. No Simbody: a test feeds it fixed readings. In a run the event
// handler BalanceController (control/balance_controller_handler.h) reads the sensors from the State,
// calls the law and applies its commands.
//
// At every sample t_k (period T_s, default 1 ms) it takes the sensors the real vehicle has (motor
// encoders, quantised by the vehicle's sensors, and the handlebar IMU, with optional noise and bias
// added here), forms
// z = [theta, phi, theta', phi'] (phi = wheel angle from the encoders, made absolute with the IMU
// pitch), advances the speed set-point, and commands the total wheel torque
//     C = -G·(z - z_ref),   z_ref = [theta_ref, x_ref/R_e, 0, v_ref/R_e]
// (R_e: the tires' loaded rolling radius, as a real vehicle's odometry is calibrated; theta_ref = 0
// but while a speed limiter tilts the platform back, ControllerMemory::pitchReference), plus a
// differential torque dC = K_yaw·(r_ref - r) for the yaw-rate command r_ref. Each motor gets
// (C ± dC)/2 / N at its shaft (right +: turning left, yaw > 0, needs the right wheel to push harder);
// the motors limit and report saturation (vehicle/motor_limits.h). The command is held until the next
// sample (zero-order hold in the motors' discrete state).
//
// Modes (ControllerMemory): Riding follows the set-point; Braking (entered by a safety mode) ramps the
// speed reference to zero at the safety deceleration; Stopped holds the vehicle where it came to rest;
// Shutdown commands no torque. A controlled shutdown (a fault) brakes at the deceleration that brings the
// vehicle to rest within its deadline (at most the safety deceleration), holds for
// `controlledShutdownHold`, then shuts down (`powered_off`). While riding, a safety mode may cap the
// speed (ControllerMemory::speedCap, the torque headroom's speed reduction): the reference then comes
// down to the cap at the safety deceleration and stays at or below it.
//
// A real stop. Decelerating, the balanced vehicle leans back and runs ahead of the reference position
// (only tracking errors lean it: about 0.25 m at 1 m/s² for scenario D's gains). To stand upright
// again it must move its wheels back under its centre of mass, so a ramp that ends at full deceleration
// ends with a roll-back: scenario D stopped 1.75 m after the trigger and then rolled back 0.25 m at up
// to 0.5 m/s. So the braking eases off: over its last `brakingRelease` seconds the deceleration falls
// linearly to zero, and the lean and the lead shrink while the vehicle still rolls forward. Braking
// ends (Stopped, logged) at the first sample after the profile where the measured (odometry) speed is
// below `stopSpeed`; the controller then holds the position reference where the profile ended (the
// vehicle is within a few centimetres of it). (A quasi-static estimate: with a lead of k per m/s² the vehicle still moves back by about
// 0.94·(a/T)·k^1.5, 4 cm for k = 0.25 m/(m/s²), a = 1 m/s², T = 3 s; scenario D: 12 cm at
// T = 1.5 s, 5 cm at 3 s. Two other fixes were tried and
// dropped: keeping the position reference within 2 cm of the vehicle (with the position term
// saturated the loop is unstable: scenario A oscillated to a fall), and the planar model's steady
// lean as feedforward (a step in the pitch reference at the start of braking: saturation and a fall).)
//
// The riderless mode. Gains designed for rider and vehicle are far too strong for the vehicle alone
// (a tenth of the pitch inertia): after a rider stepped off, they held it upright only in a limit
// cycle with both motors saturated nearly all the time (step-off-standstill, 98-100 % of the samples
// with the rider's gains). Like commercial vehicles, which have a riderless mode, the controller then
// switches to a second gain set, designed at start-up on the planar model of the vehicle alone with
// the same poles (sim/prepare_run.cpp), from the sample after the rider detection's `rider_absent`.

#include <array>
#include <cstdint>
#include <limits>
#include <optional>

#include "control/braking_settings.h"
#include "control/controller_memory_values.h"
#include "control/event_log.h"
#include "control/planar_parameters.h"
#include "control/product_settings.h"
#include "control/riderless_stop.h"
#include "control/reference_profile.h"
#include "control/speed_setpoint.h"
#include "control/vehicle_fault_settings.h"
#include "core/fields.h"
#include "core/units.h"

namespace ridersim::control {

/// What the controller's sensors get wrong (all zero: ideal sensors; encoder counts are the vehicle's).
/// What the controller's IMU gets wrong (all zero: an ideal sensor).
struct SensorImperfections {
  double pitchNoise = 0;  ///< IMU pitch noise, standard deviation [rad]
  double rateNoise = 0;   ///< IMU rate noise, standard deviation [rad/s]
  double pitchBias = 0;   ///< [rad]
  unsigned seed = 1;      ///< noise generator seed (fixed: runs are reproducible)

  template <class V>
  void fields(V& v) {
    using fields::Info;
    using yaml::Range;
    v.number(Info{"imu_pitch_noise_deg", "IMU pitch noise, standard deviation"}.in("deg", units::kDegree)
                 .within(Range::closed(0, 10)), pitchNoise);
    v.number(Info{"imu_rate_noise_deg_per_s", "IMU rate noise, standard deviation"}.in("deg/s", units::kDegree)
                 .within(Range::closed(0, 100)), rateNoise);
    v.number(Info{"imu_pitch_bias_deg", "constant IMU pitch bias"}.in("deg", units::kDegree)
                 .within(Range::closed(-10, 10)), pitchBias);
    v.integer(Info{"seed", "noise generator seed"}.within(Range::closed(0, 4294967295.0)), seed);
  }
};

/// Where a braking profile is after tau seconds (brakingProfile in balance_controller.cpp).
struct BrakingProfile {
  double lost = 0;          ///< speed lost so far [m/s]
  double deceleration = 0;  ///< now [m/s²]
  double duration = 0;      ///< from the start to zero speed [s]
};

/// Braking from |v0| at deceleration a, easing to zero over the last `release` seconds.
BrakingProfile brakingProfile(double v0, double a, double release, double tau);

/// The deceleration whose braking profile from |v0| is at rest `deadline` seconds later, at most
/// `maxDeceleration` [m/s²] (no deadline, +infinity: `maxDeceleration`).
double decelerationToStopWithin(double v0, double deadline, double release, double maxDeceleration);

/// The balance controller's settings. Its own keys, the scenario's `controller.rate_Hz` and
/// `controller.yaw_gain_Nm_per_rad_per_s`, are declared here (fields()); the scenario holds this struct
/// (scenario/scenario.h, ControllerSpec), and the IMU's imperfections are read into `sensors` by its
/// `controller.sensors` section. The braking (the base) is the scenario's safety section's; the gains,
/// the rolling radius and the hold are fixed at the run's start (sim/prepare_run.cpp).
struct BalanceControllerSettings : BrakingSettings {
  ControllerKind kind = ControllerKind::Paper;  ///< the paper's law, or the product controller
  ProductControllerSettings product;           ///< the product controller's (product_law.h)
  double rate = 1000;              ///< sampling rate [Hz]
  double yawGain = 120;            ///< K_yaw: differential torque per yaw-rate error [N·m·s/rad]
  SensorImperfections sensors;
  std::array<double, 4> gains{};   ///< G: C = -G·(z - z_ref) [N·m/rad, N·m/rad, N·m·s/rad, N·m·s/rad]
  /// G for the vehicle alone, used once the rider detection finds nobody on the platform
  /// (ControllerMemory::riderless); empty: `gains` throughout (header: the riderless mode).
  std::optional<std::array<double, 4>> riderlessGains;
  /// The planar model of the vehicle alone, rotors included: the product law plans its riderless stop
  /// on it (control/riderless_stop.h); empty: it brakes as the safety braking does.
  std::optional<PlanarParameters> riderlessPlant;
  double rollingRadius = 0;        ///< R_e [m]
  /// Each wheel's static normal force [N] and spin inertia with its rotor seen through the gear
  /// [kg·m²]: the product controller's tyre-force and slip estimate (control/ground_speed_estimator.h).
  double staticWheelLoad = 0;
  double wheelSpinInertia = 0;
  /// The product's yaw loop (control/yaw_loop.h): the vehicle's yaw inertia about the vertical through its
  /// mass centre, rider included, in the starting posture [kg·m²] and the track width [m] (either 0: no
  /// yaw axis known, no yaw loop), and the most torque a motor puts on its wheel (peak torque through the
  /// gear) [N·m] (control/torque_allocation.h; infinity: no limit).
  double yawInertia = 0;
  double trackWidth = 0;
  double maxWheelTorque = std::numeric_limits<double>::infinity();
  /// The lateral acceleration that tips the vehicle over its outer wheel, g·(b/2)/h with h the mass
  /// centre of everything above the ground at the start [m/s²] (control/yaw_loop.h, tippingAcceleration;
  /// 0: not known, no roll-over cap).
  double tippingAcceleration = 0;
  /// A controlled shutdown holds at rest this long, then powers off [s]: the vehicle fault's
  /// `hold_at_rest_s`, whose default this is.
  double controlledShutdownHold = VehicleFaultSettings{}.holdAtRest;

  /// The sampling period T_s [s] (computed as the run always has: 1 / rate).
  double period() const { return 1.0 / rate; }
  /// The yaw axis the product's yaw loop is designed on (control/yaw_loop.h).
  YawAxis yawAxis() const {
    return {effectiveYawInertia(yawInertia, wheelSpinInertia, trackWidth, rollingRadius), trackWidth, rollingRadius};
  }

  template <class V>
  void fields(V& v) {
    using fields::Info;
    v.number(Info{"rate_Hz", "sampling rate"}.in("Hz").within(yaml::Range::closed(50, 20000)), rate);
    v.number(Info{"yaw_gain_Nm_per_rad_per_s", "differential torque per yaw-rate error"}.in("N·m·s/rad")
                 .within(yaml::Range::closed(0, 1e4)), yawGain);
    v.choice(Info{"mode", "paper: the paper's pole-placement law; product: the product controller (speed estimate, "
                  "traction control, flight, smoothed set-points, drive cut)"}, kind);
    v.section(Info{"product", "the product controller's settings (with mode: product)"}, product);
  }
};

/// What the vehicle's sensors read at one sample (vehicle/vehicle_sensors.h: signs and frames), ideal:
/// the law adds the imperfections of its settings. Per side: indexed by sideIndex().
struct SensorReadings {
  double time = 0;                   ///< the sample's time t_k [s]
  double pitch = 0;                  ///< IMU chassis pitch theta [rad]
  double pitchRate = 0;              ///< IMU [rad/s]
  double yawRate = 0;                ///< IMU [rad/s]
  std::array<double, 2> wheelAngle{};  ///< encoders: each wheel relative to the chassis [rad]
  std::array<double, 2> wheelSpeed{};  ///< encoders [rad/s]
  double accelerometerVelocity = 0;    ///< the longitudinal accelerometer's integral (vehicle_sensors.h) [m/s]
  double accelerometerVerticalVelocity = 0;  ///< its vertical channel's integral (vehicle_sensors.h) [m/s]
};

/// The law's output to the motors: each one's commanded shaft torque [N·m], by sideIndex() (the
/// motors limit them: vehicle/motor_limits.h).
struct MotorCommands {
  std::array<double, 2> shaftTorque{};
};

/// The yaw rate a sample commands and the one the IMU reads (with its imperfections) [rad/s].
struct YawRates {
  double reference = 0;
  double measured = 0;
};

class BalanceLaw {
 public:
  /// `gearRatio`: N, motor shaft turns per wheel turn.
  BalanceLaw(BalanceControllerSettings settings, SpeedSetpoint setpoint, ReferenceProfile yawRate, double gearRatio);

  /// One sample at `in.time`: advances `memory` (mode, references, torques), appends what happened to
  /// `log`, and returns the motors' commands (zero once shut down).
  MotorCommands sample(const SensorReadings& in, ControllerMemoryValues& memory, EventLog& log) const;
  /// The product controller's sample (control/product_law.h; mode: product).
  MotorCommands sampleProduct(const SensorReadings& in, ControllerMemoryValues& memory, EventLog& log) const;

  const BalanceControllerSettings& settings() const { return settings_; }

 private:
  /// z = [theta, phi, theta', phi'] with the sensor imperfections of sample k.
  std::array<double, 4> measure(const SensorReadings& in, std::uint64_t sampleIndex) const;
  SpeedReference nextReference(ControllerMemoryValues& m, double t, const std::array<double, 4>& z,
                               EventLog& log) const;
  /// The set-point's reference limited to a safety mode's speed cap (torque headroom).
  SpeedReference capped(SpeedReference r, const SpeedReference& previous, double cap) const;
  SpeedReference brakingReference(ControllerMemoryValues& m, double t, const std::array<double, 4>& z,
                                  EventLog& log) const;
  /// The yaw-rate reference (recorded in `m`) and the measured yaw rate at sample k.
  YawRates yawRates(const SensorReadings& in, ControllerMemoryValues& m, std::uint64_t k) const;
  /// The paper's yaw command's differential torque dC = K_yaw·(r_ref - r) at sample k.
  double differentialTorque(const SensorReadings& in, ControllerMemoryValues& m, std::uint64_t k) const;
  /// A controlled shutdown's end: the motors off once the vehicle has held at rest for the hold time.
  void powerOffAfterControlledStop(ControllerMemoryValues& m, double t, EventLog& log) const;

  BalanceControllerSettings settings_;
  SpeedSetpoint setpoint_;
  ReferenceProfile yawRate_;
  double gearRatio_;
  /// The product law's stop of the vehicle alone (riderless_stop.h), given its riderless plant.
  std::optional<RiderlessStop> riderlessStop_;
};

}  // namespace ridersim::control

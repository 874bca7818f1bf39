#pragma once
// The controller's kind, and the settings of the product controller (control/product_law.h).
// `controller.mode: paper` (the default) is the paper's pole-placement law exactly as it was;
// `product` is the controller a vehicle maker would ship on the same gains: speed feedback on a
// ground-speed estimate, slip damping, traction control, flight handling, jerk-limited set-points and
// a drive cut after the rider leaves. Defaults: src/control/README.md, "The product controller".

#include <array>
#include <string_view>
#include <utility>

#include "core/fields.h"
#include "core/named_enum.h"
#include "control/yaw_loop.h"
#include "core/units.h"

namespace ridersim::control {

enum class ControllerKind { Paper, Product };

}  // namespace ridersim::control

namespace ridersim {
template <>
struct EnumNames<control::ControllerKind> {
  static constexpr std::array<std::pair<control::ControllerKind, std::string_view>, 2> table{
      {{control::ControllerKind::Paper, "paper"}, {control::ControllerKind::Product, "product"}}};
};
}  // namespace ridersim

namespace ridersim::control {

/// A scenario's `controller.product` (used with `controller.mode: product`).
struct ProductControllerSettings {
  double slipGain = 20;            ///< k_s: wheel torque per wheel-speed error from the estimate, both wheels [N·m·s/rad]
  double crossover = 30;           ///< w_c: how fast the estimate follows a trusted wheel speed [1/s]
  double trustAcceleration = 3;    ///< a wheel accelerating this much faster than the vehicle is not trusted [m/s²]
  /// Traction control's thresholds in slip ratio kappa = (R·omega - v_hat)/max(|v_hat|, v_floor)
  /// (control/traction_control.h): where it starts [1], where a wheel's drive share is gone [1], and
  /// v_floor [m/s]: up to it the thresholds are the slip velocities 0.15 and 0.35 m/s. 2.8 m/s, the
  /// type-approval track's top speed: thresholds growing with speed from 1.5 m/s (kappa 0.1 and 0.233)
  /// let the kerb's impact slip past the track's 0.5 m/s (control/README.md, "Ground speed and the tyre's slip").
  double slipRatioOnset = 0.15 / 2.8;
  double slipRatioLimit = 0.35 / 2.8;
  double slipRatioFloor = 2.8;
  double spinAcceleration = 6;     ///< relative wheel acceleration where a wheel's drive share is gone [m/s²]
  /// The spin gate's low-pass time constant (control/traction_control.h) [s]; 0 (the default): one
  /// sample's reading. 5 and 20 ms measured worse on the 45° kerb (src/control/README.md, "The yaw loop").
  double spinFilter = 0;
  /// The spin gate's limit raised to this share of a free wheel's acceleration under the last sample's
  /// torque, R·|tau|/J_w (control/traction_control.h, spinAccelerationLimit) [1]; 0: the fixed
  /// spinAcceleration alone. A wheel climbing an edge turns about it faster than the vehicle moves
  /// forward while the impact slows the vehicle more than the wheel: the fixed limit reads that loaded
  /// wheel as spinning up and cuts its torque (src/control/README.md, "The pothole at 2.8 m/s"). A
  /// wheel in the air gains R·|tau|/J_w; one that gains half of it still passes half its torque to
  /// the ground, and 0.5 (the default) cuts only a wheel that passes less.
  double spinFreeWheelShare = 0.5;
  /// The balance torque shared over the wheels that grip (control/torque_allocation.h, allocateOverGrip);
  /// false (the default): each wheel's torque cut by its own share. Measured worse on the 45° kerb.
  bool balanceOverGrip = false;
  /// The balance torque's travel part (position and speed errors) saturated at what a speed error of
  /// this alone asks [m/s], the position reference moved with it (product_law.h, 3.); 0: not saturated,
  /// the paper's law's linear feedback on any error. On the type-approval track (with the two-step
  /// riderless return then shipped) 0.25 / 0.5 / 1.0 passed 84 / 83 / 77 of its 110 runs, 0 passed 68
  /// (src/control/README.md, "Saturating the speed error").
  double maxSpeedError = 0.5;
  double maxAcceleration = 3;      ///< the reference's acceleration limit [m/s²]
  double jerkLimit = 6;            ///< the reference's jerk limit [m/s³]
  /// An external speed profile's own acceleration changes are reached at this jerk (its S-curve,
  /// control/profile_s_curve.h) [m/s³]; 0: the profile as given.
  double profileJerk = 3;
  /// Its braking's onsets and releases paced as the inverted pendulum allows, at this rate
  /// (control/paced_braking.h) [1/s]; 0: reached at the profile jerk like every other corner.
  double brakingPace = 2;
  double driveCutDelay = 0.5;      ///< from the last foot off, this long and at rest, then motors off [s]
  double driveCutPitch = 2 * units::kDegree;      ///< ... with |pitch| at most this (control/drive_cut.h) [rad]
  double driveCutPitchRate = 10 * units::kDegree; ///< ... and |pitch rate| at most this [rad/s]
  /// The riderless stop after rider_absent (control/riderless_stop.h): the chassis' tilt braking
  /// forward and reversing [rad], the time to tilt and each step of coming back [s], and where the
  /// return's first step ends, as a fraction of the tilt.
  double riderlessStopForwardPitch = 28 * units::kDegree;
  double riderlessStopBackwardPitch = 17 * units::kDegree;
  double riderlessStopRamp = 0.15;
  /// 0, one step: on the simulated vehicle the two steps' planar advantage does not hold (after the
  /// 1 m/s dismount it ends 1.5-1.6 cm from the first rest for 70-100 kg, where half-way first
  /// ends 0.5 cm for 70 kg but 2.6 cm for 100 kg; src/control/README.md, "Drive cut after a dismount").
  double riderlessStopReturnFraction = 0;
  /// The vehicle alone's gains (after both feet are off) are designed on `controller.poles` times this,
  /// on the plant as built (sim/prepare_run.cpp; 2 and 3 tracked the 130 kg dismount worse: control/README.md).
  double riderlessPoleScale = 1;
  double accelerometerNoise = 0;   ///< longitudinal accelerometer noise, standard deviation per sample [m/s²]
  double obstacleGate = 0.5;       ///< the platform force is an obstacle's this long after a wheel's transient [s]
  /// ... or after the base's vertical acceleration (the accelerometer's vertical channel) passed this
  /// [m/s²]; 0: not read. A rider's crouch moves the rider, not the base (scenario D: at most 0.6 m/s²);
  /// a kerb's impact or a ramp's kink shakes the base (33 and 10 m/s²) and with it the platform force,
  /// by more than a crouch's rise, while the wheels roll on without the transient the wheel gate needs.
  double obstacleVerticalAcceleration = 3;
  double obstacleConfirm = 0.01;   ///< a panic detector's trip waits this long for an obstacle gate [s]
  /// The panic detectors read the platform force less the rider's standing weight over g times the
  /// base's vertical acceleration (control/safety_detector.h, the base's acceleration): a kerb climbed
  /// from standstill lifts the rider with the base, which is not a crouch. false: the raw force.
  bool detectorBaseCompensation = true;
  double positionLeak = 1;         ///< the position reference's time constant toward the estimate while moving [s]; 0: none
  /// The estimator's model of its tyres: longitudinal slip stiffness per load C_kappa/F_z [1] (0: none,
  /// the wheels read as they turn). 15: the shipped brush tyre's (bodies/vehicle.yaml, tire set brush),
  /// the tyre a maker would calibrate for; a real tyre within half to twice that keeps scenario A's
  /// peak wheel torque within 10 % (control/README.md, "Ground speed and the tyre's slip").
  /// 0 by default: the shipped tyre (the paper's law) has no slip stiffness; the brush set's is 15.
  double tyreSlipStiffnessPerLoad = 0;
  YawLoopSettings yaw;             ///< the yaw-rate loop with heading hold (control/yaw_loop.h)
  /// The drive cut waits for the speed the unpowered vehicle would roll on at to fall within this
  /// (control/drive_cut.h, RiderlessStop::unpoweredSpeed) [m/s]; 0 (the default): it does not wait.
  /// Opt-in: 0.01 held the 100-130 kg dismounts past the 1 s (control/README.md, "Drive cut after a dismount").
  double driveCutDrift = 0;

  template <class V>
  void fields(V& v) {
    using fields::Info;
    using yaml::Range;
    v.number(Info{"slip_gain_Nm_s_per_rad", "wheel torque per wheel-speed error from the ground-speed estimate"}
                 .in("N·m·s/rad").within(Range::closed(0, 1000)), slipGain);
    v.number(Info{"estimator_crossover_per_s", "how fast the ground-speed estimate follows a trusted wheel speed"}
                 .in("1/s").within(Range::closed(0.01, 100)), crossover);
    v.number(Info{"trust_acceleration_m_per_s2", "a wheel accelerating this much faster than the vehicle is not "
                  "trusted"}.in("m/s²").within(Range::closed(0.1, 100)), trustAcceleration);
    v.number(Info{"slip_onset_ratio", "slip ratio (R·omega - v)/max(|v|, slip_ratio_floor_m_per_s), against the "
                  "estimate, where traction control starts (default 0.15/2.8: 0.15 m/s of slip up to the "
                  "floor speed)"}.within(Range::closed(0.005, 2)), slipRatioOnset);
    v.number(Info{"slip_limit_ratio", "slip ratio where a wheel's drive share is gone (default 0.35/2.8: "
                  "0.35 m/s up to the floor speed)"}
                 .within(Range::closed(0.01, 4)), slipRatioLimit);
    v.number(Info{"slip_ratio_floor_m_per_s", "the slip ratio is taken against at least this speed (below it "
                  "the thresholds are slip velocities: the ratios times this speed)"}.in("m/s")
                 .within(Range::closed(0.05, 10)),
             slipRatioFloor);
    v.number(Info{"spin_acceleration_m_per_s2", "relative wheel acceleration where a wheel's drive share is gone"}
                 .in("m/s²").within(Range::closed(0.1, 100)), spinAcceleration);
    v.number(Info{"spin_filter_s", "the relative wheel acceleration traction control reads is low-passed over this "
                  "(a loaded tyre's slip settling after a torque step is not a spin-up; 0: one sample's)"}
                 .in("s").within(Range::closed(0, 0.2)), spinFilter);
    v.number(Info{"spin_free_wheel_share", "the spin gate's limit is at least this share of what the last "
                  "torque would give a wheel in the air, R·|torque|/J_w (0: spin_acceleration_m_per_s2 alone)"}
                 .within(Range::closed(0, 1)), spinFreeWheelShare);
    v.flag(Info{"balance_over_grip", "the wheel that grips takes the balance torque the other cannot pass (false: "
                "each wheel's torque cut by its own traction share)"}, balanceOverGrip);
    v.number(Info{"max_speed_error_m_per_s", "the balance torque's position and speed feedback saturated at what "
                  "this speed error alone asks, the position reference moved with it; 0: not saturated"}
                 .in("m/s").within(Range::closed(0, 10)), maxSpeedError);
    v.number(Info{"max_acceleration_m_per_s2", "the speed reference's acceleration limit"}.in("m/s²")
                 .within(Range::closed(0.1, 20)), maxAcceleration);
    v.number(Info{"jerk_limit_m_per_s3", "the speed reference's jerk limit"}.in("m/s³")
                 .within(Range::closed(0.1, 1000)), jerkLimit);
    v.number(Info{"profile_jerk_m_per_s3", "an external speed profile is followed as its S-curve: each change of "
                  "its acceleration reached at this jerk, ending on the profile's speed and position (0: the profile "
                  "as given)"}.in("m/s³").within(Range::closed(0, 1000)), profileJerk);
    v.number(Info{"braking_pace_per_s", "an external profile's braking begins and eases exponentially at this rate "
                  "instead, so the vehicle does not speed up first nor roll back after (below √(g/H), about 3 for "
                  "a 70 kg rider; 0: at the profile jerk like every other change)"}.in("1/s")
                 .within(Range::closed(0, 20)), brakingPace);
    v.number(Info{"drive_cut_delay_s", "from the last foot off, this long and at rest (stopped), then switch the "
                  "motors off"}.in("s").within(Range::closed(0, 5)), driveCutDelay);
    v.number(Info{"drive_cut_pitch_deg", "... and only with the chassis within this pitch of upright (the riderless "
                  "chassis hangs below the axle: cut while tilted, it swings and rolls the wheels)"}
                 .in("deg", units::kDegree).within(Range::closed(0.1, 30)), driveCutPitch);
    v.number(Info{"drive_cut_pitch_rate_deg_per_s", "... and its pitch rate at most this"}
                 .in("deg/s", units::kDegree).within(Range::closed(0.1, 500)), driveCutPitchRate);
    v.number(Info{"riderless_stop_forward_pitch_deg", "after rider_absent the vehicle alone stops with its chassis "
                  "tilted forward this far (braking forward; under the 30° forward pitch shutdown)"}
                 .in("deg", units::kDegree).within(Range::closed(1, 45)), riderlessStopForwardPitch);
    v.number(Info{"riderless_stop_backward_pitch_deg", "... tilted back this far (braking a reversing vehicle; under "
                  "the 20° backward pitch shutdown)"}.in("deg", units::kDegree).within(Range::closed(1, 45)),
             riderlessStopBackwardPitch);
    v.number(Info{"riderless_stop_ramp_s", "... reaching that tilt over this, and each step of coming back upright"}
                 .in("s").within(Range::closed(0.02, 2)), riderlessStopRamp);
    v.number(Info{"riderless_stop_return_fraction", "... coming back first to this fraction of the tilt, then "
                  "upright as it comes to rest (0: in one step; swung back upright at rest, the chassis rolls the "
                  "vehicle back)"}.within(Range::closed(0, 0.95)), riderlessStopReturnFraction);
    v.number(Info{"riderless_pole_scale", "the vehicle alone (both feet off) balances on gains designed for "
                  "controller.poles times this, on the vehicle as built"}.within(Range::closed(0.2, 20)),
             riderlessPoleScale);
    v.number(Info{"accelerometer_noise_m_per_s2", "longitudinal accelerometer noise, standard deviation"}
                 .in("m/s²").within(Range::closed(0, 10)), accelerometerNoise);
    v.number(Info{"obstacle_gate_s", "after a wheel accelerated faster than the vehicle by trust_acceleration (a "
                  "kerb's impact, a wheel leaving or landing), the panic detectors do not brake for this long"}
                 .in("s").within(Range::closed(0, 5)), obstacleGate);
    v.number(Info{"obstacle_vertical_acceleration_m_per_s2", "... also after the base's vertical acceleration "
                  "(the accelerometer's vertical channel) passed this (a kerb's impact shakes the base, a crouch "
                  "does not; 0: not read)"}
                 .in("m/s²").within(Range::closed(0, 100)), obstacleVerticalAcceleration);
    v.number(Info{"obstacle_confirm_s", "a panic detector's trip brakes only if no obstacle gate opens this long "
                  "after it"}.in("s").within(Range::closed(0, 0.1)), obstacleConfirm);
    v.flag(Info{"detector_base_compensation", "the panic detectors read the platform force less the rider's "
                "standing weight over g times the base's vertical acceleration (the accelerometer's vertical "
                "channel; false: the raw force)"}, detectorBaseCompensation);
    v.number(Info{"position_leak_s", "time constant of the position reference toward the estimated position while "
                  "riding and braking (0: none, the paper's position integral)"}.in("s")
                 .within(Range::closed(0, 100)), positionLeak);
    v.number(Info{"tyre_slip_stiffness_per_load", "the ground-speed estimate's model of the tyres: longitudinal "
                  "slip stiffness per load C_kappa/F_z; each wheel's speed is read less the slip its tyre needs for "
                  "the motor's force (0: no model, the wheels as they turn, for the paper's tyre law; 15 for the brush "
                  "tyre set)"}
                 .within(Range::closed(0, 1000)), tyreSlipStiffnessPerLoad);
    v.section(Info{"yaw", "the yaw loop: yaw-rate feedback of a designed bandwidth with heading hold (replaces "
                   "controller.yaw_gain_Nm_per_rad_per_s, the paper's)"}, yaw);
    v.number(Info{"drive_cut_drift_m_per_s", "... and only once the speed the vehicle would roll on at unpowered "
                  "(its wheels' momentum with the chassis' swing, v + R·M12·pitch rate/M22) is at most this (0: "
                  "not checked)"}.in("m/s").within(Range::closed(0, 1)), driveCutDrift);
  }
};

}  // namespace ridersim::control

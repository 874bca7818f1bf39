#pragma once
// The product controller (`controller.mode: product`): BalanceLaw::sampleProduct, on the paper's gains
// G and the same sensors plus a longitudinal accelerometer (vehicle/vehicle_sensors.h). Per sample:
// 1. the ground-speed estimate v_hat, x_hat (control/ground_speed_estimator.h) from the accelerometer's
//    increment and the trusted wheel speeds, each less the slip its tyre needs for the force the last
//    sample's torque put through it (`tyre_slip_stiffness_per_load`): in steady slip the estimate
//    stays on the ground speed instead of drifting to the wheel's;
//    A wheel accelerating against the vehicle faster than the estimator trusts opens the safety
//    detector's obstacle gate (control/safety_detector.h): a kerb's impact is not a rider's crouch;
//    so does the base's vertical acceleration past `obstacle_vertical_acceleration_m_per_s2` (the
//    accelerometer's vertical channel): a wheel rolling onto a kerb without slipping shakes the
//    platform force by more than a crouch, and opened no wheel gate;
// 2. the set-point as the paper's law forms it (rider's lean or profile, safety braking, speed cap),
//    jerk-limited (control/jerk_limited_reference.h) while a safety mode brakes or caps the speed;
//    its position, while riding and braking (the set-point not at rest), leaks toward x_hat at
//    1/`position_leak_s`: the paper's position integral catches up after a ramp the distance the
//    vehicle lagged during it (a 36 % speed overshoot after G's 1 m/s² ramp to 2.2 m/s) and, after a
//    braked stop, rolls the vehicle back by the lead it built while braking (D: 5.5 cm); with the
//    leak neither is driven back (control/loaded_planar_model.h: stable on every load, ζ 0.58 at
//    full load). At rest it holds, so a parked vehicle does not creep down a slope;
// 3. the balance torque C = -G·([theta, x_hat/R, theta', v_hat/R] - z_ref): the paper's law with the
//    speed and position feedback on the estimate instead of the wheels. The paper's wheel-speed gain
//    G_4 < 0 feeds the wheels' own spin back positively: on an unloaded wheel it spins the wheel up
//    (control/loaded_planar_model.h: the paper's loop is unstable below about 65 % of the static load);
//    on the estimate it does not. Its travel part (the position and speed terms) is saturated at what
//    a speed error of `max_speed_error_m_per_s` (0.5 m/s) alone asks, and the position reference is
//    moved while it is (back-calculation, so that no position error winds up): on the planar model of
//    the design a step of the speed error of 0.25 m/s leans the chassis 8.4°, 0.5 m/s 16.6°, and
//    1.0 m/s throws it over, so a vehicle thrown far ahead of its set-point (caught after a pothole's
//    exit, 1.9 m/s ahead) is braked as from a 0.5 m/s step, not with the lean that would brake all of
//    it at once (src/control/README.md, "Saturating the speed error");
// 4. the yaw loop's differential torque dC (control/yaw_loop.h: yaw-rate feedback of a designed bandwidth
//    with heading hold), the wheels' (C ± dC)/2 shared balance first (control/torque_allocation.h);
//    per wheel: the share of its torque its traction allows (control/traction_control.h) plus the slip
//    damping -k_s/2·(omega - v_hat/R), the only feedback of a wheel's own spin, and negative: a wheel
//    that has lost its drive share (slipping, spinning up, in the air) is held at the ground speed;
// 5. from the first sample both load cells read no foot (rider_detection.h): the vehicle alone balances
//    on its riderless gains; after rider_absent its brake-to-stop runs, and once it is at rest
//    (stopped) and `drive_cut_delay_s` after the last foot left, the motors are switched off
//    (powered_off).
// On a gripping wheel the slip term vanishes (R·omega = v_hat) and C is the paper's law: the same
// poles at full load.

#include "control/balance_controller.h"

# The rider steps off the vehicle riding at 1 m/s (rider detection). The run starts at
# 1 m/s on an external set-point. At t = 0.5 s the left foot and both hands let go; the rider stands
# on the right foot, which leaves at t = 0.8 s, and the ground support (driver/dismount_support.h)
# takes the rider 0.5 m back and down to the ground over 0.6 s. rider_foot_off (left) at 0.7 s,
# rider_absent 0.3 s after the second foot (0.6 s after the first), at 1.100 s: the controller switches
# to its riderless gains and brakes from 1 m/s at 1 m/s², easing off over the braking's whole 2 s
# (braking_release_s 3 s, cut to 2·v/a): v0·T - a·T²/3 = 0.667 m by the profile. Measured: `stopped`
# at 3.292 s, 0.713 m from rider_absent (1.31 m from the first release); roll-back 4.9 cm; held within
# 2.3 cm of the stop point for the 2.2 s to the end (`held`, tolerance 5 cm); |pitch| at most 17.4°
# (the riderless vehicle swinging forward while braking; limit 20°). src/driver/README.md, "A rider who steps off".
name: step-off-1mps
description: The rider steps off at 1 m/s; the load cells empty, rider_absent, the vehicle brakes to a stop and holds
duration_s: 5.5

subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver:
  model: segmented
  motion: ../motions/still.yaml
  step_off:
    time_s: 0.5                      # the left foot and both hands leave, [0, 3600] s ...
    second_foot_after_s: 0.3         # ... the right foot this long after, [0, 5] s; both before duration_s
    step_back_m: 0.5                 # the pelvis ends this far behind where it was, [0, 3] m ...
    step_duration_s: 0.6             # ... and down by the platform's height, over this, [0.05, 10] s
vehicle:
  file: ../bodies/vehicle.yaml

setpoint:
  initial_speed_m_per_s: 1.0
  speed:
    - hold: {duration_s: 1}

controller:
  gains: design
  poles: "-5±1.02i,-10±2.03i"

safety:
  enabled: true
  braking_deceleration_m_per_s2: 1.0
  braking_release_s: 3.0
  rider_detection: {enabled: true, foot_threshold_N: 50, warning_time_s: 0.2, absent_time_s: 0.3}
  hold_check_s: 2
  hold_tolerance_m: 0.05

outputs:
  rate_Hz: 200

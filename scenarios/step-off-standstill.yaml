# The rider steps off the vehicle standing still (rider detection). At t = 0.5 s the left
# foot and both hands let go; the rider stands on the right foot, which leaves at t = 0.8 s, and the
# ground support (driver/dismount_support.h) takes the rider 0.5 m back and down to the ground over
# 0.6 s. The load cells read nothing from each release on (< 1e-10 N): rider_foot_off (left) at
# 0.700 s, (right) at 1.000 s, rider_absent 0.3 s after the second foot (0.6 s after the first), at
# 1.100 s; the controller switches to its riderless gains. The vehicle, already at rest, is `stopped`
# at 1.103 s after 0.02 mm; roll-back 1.1 cm; held within 0.9 cm of the stop point for the 2.4 s to
# the end (`held`, tolerance 5 cm); |pitch| at most 2.4°. src/driver/README.md, "A rider who steps off".
name: step-off-standstill
description: The rider steps off at standstill; the load cells empty, rider_absent, the vehicle holds
duration_s: 3.5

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
  speed:
    - hold: {duration_s: 1}

controller:
  gains: design
  poles: "-5±1.02i,-10±2.03i"

safety:
  enabled: true
  rider_detection: {enabled: true, foot_threshold_N: 50, warning_time_s: 0.2, absent_time_s: 0.3}
  hold_check_s: 2
  hold_tolerance_m: 0.05

outputs:
  rate_Hz: 200

# Scenario F: up a 10 % grade and down again at 1.5 m/s, the paper's controller and gains
# (bodies/grounds/slope-10pct-up-down.yaml: level to 3 m, 10 % from 5 m to 14 m, -10 % from 18 m
# to 27 m, level from 29 m). The external set-point holds 1.5 m/s all the way: on the grade the
# controller needs a steady wheel torque against the slope, which it gets from a steady pitch
# offset and a lag behind the set-point (src/ground/README.md, "Ground: slopes, friction zones, kerbs").
name: F-slope-up-down
description: 1.5 m/s up a 10 % grade and down again, standing driver
duration_s: 24

subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver:
  model: segmented
  motion: ../motions/still.yaml
vehicle:
  file: ../bodies/vehicle.yaml
ground: ../bodies/grounds/slope-10pct-up-down.yaml

setpoint:
  speed:
    - hold: {duration_s: 0.5}
    - ramp: {to_m_per_s: 1.5, rate_m_per_s2: 1.0}

controller:
  gains: design
  poles: "-5±1.02i,-10±2.03i"

safety:
  enabled: true
  detectors: [relative]

outputs:
  rate_Hz: 100
  snapshots: {times_s: [8.0, 15.0], views: [side]}

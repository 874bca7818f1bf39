# Normal riding for the detectors' false-alarm study (scenarios/studies/detector-false-alarms-*.yaml):
# an upright rider holding the reference posture (motions/still.yaml) rides up through the speed
# range to 3 m/s at 1 m/s², cruises, and brakes hard (2 m/s², twice the safety braking) to a halt.
# No detector acts: each records its peak statistic (summary.json, safety.panic_detectors).
name: normal-riding-speed-range
description: Upright rider, 0 to 3 m/s at 1 m/s², cruise, hard braking at 2 m/s² to a halt; detectors recording only
duration_s: 6.5

subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver:
  model: segmented
  motion: ../motions/still.yaml
vehicle:
  file: ../bodies/vehicle.yaml

setpoint:
  speed:
    - hold: {duration_s: 0.5}
    - ramp: {to_m_per_s: 3.0, rate_m_per_s2: 1.0}
    - hold: {duration_s: 1}
    - ramp: {to_m_per_s: 0, rate_m_per_s2: 2.0}

controller:
  gains: design
  poles: "-5±1.02i,-10±2.03i"

safety:
  enabled: false                     # record only

outputs:
  rate_Hz: 200
  plots: false
  snapshots: {times_s: []}

# Scenario G: a 6 cm kerb across the path at x = 4 m, met at 1.5 m/s by a driver
# standing upright (bodies/driver-posture-upright.yaml), both wheels at once. The tires envelop the
# kerb's corner (src/vehicle/tire_envelope.h): the wheel load rises, the corner pushes the wheels back
# and up, and the controller must give the torque to lift the vehicle onto the kerb. summary.json's
# ground.features[0] says whether it climbed it, and if not why: its outcome and reasons (src/ground/README.md,
# "Ground: slopes, friction zones, kerbs").
name: G-kerb-6cm
description: A 6 cm kerb at 1.5 m/s, upright driver
duration_s: 8

subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver:
  model: segmented
  motion: ../motions/still.yaml
  posture: ../bodies/driver-posture-upright.yaml
vehicle:
  file: ../bodies/vehicle.yaml
ground: ../bodies/grounds/kerb-6cm.yaml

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
  rate_Hz: 500
  # Also at the events that end a run at the kerb (the safety triggers' own snapshots are taken anyway):
  # the first recorded sample at or after each (src/pictures/README.md, "Pictures, plots and the run report").
  snapshots: {times_s: [3.4, 3.7], views: [side], at_events: [foot_lift_off, pitch_limit_shutdown, fell]}

# Scenario H: wet tiles (mu 0.3 / 0.25 against the tires' 0.95 / 0.75 on asphalt) under
# the right wheel only while the vehicle accelerates at 1 m/s², from the start to x = 5 m, then a wet
# stretch under both wheels from 8.5 m to 15 m where it brakes hard (1.5 m/s²) from 2.5 m/s
# (bodies/grounds/wet-tiles-right.yaml). A one-sided patch lets the wet wheel slip while the other
# grips, and the vehicle yaws, if the traction asked of it passes mu·F_z; the braking slides if the
# controller's braking transient asks more than the wet road's grip (src/ground/README.md, "Ground: slopes, friction
# zones, kerbs").
name: H-wet-patch
description: Acceleration with the right wheel on wet tiles, then hard braking on a wet stretch
duration_s: 12

subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver:
  model: segmented
  motion: ../motions/still.yaml
vehicle:
  file: ../bodies/vehicle.yaml
ground: ../bodies/grounds/wet-tiles-right.yaml

setpoint:
  speed:
    - hold: {duration_s: 0.5}
    - ramp: {to_m_per_s: 2.5, rate_m_per_s2: 1.0}
    - hold: {duration_s: 2.3}
    - ramp: {to_m_per_s: 0, rate_m_per_s2: 1.5}

controller:
  gains: design
  poles: "-5±1.02i,-10±2.03i"

safety:
  enabled: true
  detectors: [relative]

outputs:
  rate_Hz: 200

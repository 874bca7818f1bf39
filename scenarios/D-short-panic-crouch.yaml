# Scenario D shortened for the detector studies (scenarios/studies/detector-detection.yaml): the
# external set-point ramps to 1.5 m/s by 2 s, and the driver crouches at 3 s (the study varies the
# crouch's depth and speed through driver.motion). No detector acts, so that the force the detectors
# see is the rider's, never the braking's, over the whole run: every detector records its peak
# statistic and the time it would have fired (summary.json, safety.panic_detectors).
name: D-short-panic-crouch
description: External 1.5 m/s set-point, panic crouch at t = 3 s, detectors recording only
duration_s: 5

subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver:
  model: segmented
  motion: ../motions/panic-crouch-at-3s-25deg-0.4s.yaml
vehicle:
  file: ../bodies/vehicle.yaml

setpoint:
  speed:
    - hold: {duration_s: 0.5}
    - ramp: {to_m_per_s: 1.5, rate_m_per_s2: 1.0}

controller:
  gains: design
  poles: "-5±1.02i,-10±2.03i"

safety:
  enabled: false                     # record only: no action changes the force the detectors see

outputs:
  rate_Hz: 200
  plots: false
  snapshots: {times_s: []}

# Disturbance rejection at speed (the paper's section VI): the push of I-push-standstill
# (100 N, 0.2 s, impulse 20 N·s, forward on the rider's back at t = 1 s) while riding at 1.5 m/s from
# the start (initial_speed_m_per_s). Measured against the set-point: the vehicle surges 1.24 m/s above it
# and pitches back by up to 10.15°, runs 0.236 m ahead of its position reference, falls back in line
# and settles 6.15 s after the push began, 3 mm from the reference. No safety trigger. src/model/README.md,
# "Disturbances" (and scenarios/README.md).
name: I-push-at-speed
description: The same 100 N, 0.2 s push on the rider's back while riding at 1.5 m/s; the vehicle surges and comes back to its set-point
duration_s: 8

subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver:
  model: segmented
  motion: ../motions/still.yaml
vehicle:
  file: ../bodies/vehicle.yaml

setpoint:
  initial_speed_m_per_s: 1.5
  speed:
    - hold: {duration_s: 1}

controller:
  gains: design
  poles: "-5±1.02i,-10±2.03i"

safety:
  enabled: true

disturbances:
  - push:
      force_N: 100                   # held force, [0.1, 10^4] N
      duration_s: 0.2                # width at half force, [0.002, 60] s: impulse = force_N × duration_s
      edge_s: 0.02                   # raised-cosine rise and fall (default), at most duration_s
      start_s: 1.0                   # the force begins to rise, before duration_s
      segment: Torso                 # a segment of the driver, Table III's name
      point_m: [-0.10, 0.15, 0]      # on the back: behind the lumbar joint's axis, at the trunk's mid-height (segment frame); or point: com | <landmark>
      direction: forward             # forward | backward | left | right (horizontal, heading at start_s) or [x, y, z] in Ground
      # settle_speed_m_per_s: 0.02, settle_pitch_deg: 0.5, settle_hold_s: 0.5   (when it counts as settled)

outputs:
  rate_Hz: 200

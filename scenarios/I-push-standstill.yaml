# Disturbance rejection at standstill (the paper's section VI): a 100 N, 0.2 s push on the
# rider's back, forward, at t = 1 s. The push is a smoothed rectangle (model/force_pulse.h): 100 N
# held, raised-cosine edges of 20 ms, 0.2 s wide at half force, impulse exactly 100 × 0.2 = 20 N·s.
# Measured: the vehicle drives forward under the rider (speed up to 1.22 m/s at 1.2 s) and the chassis
# pitches back by up to 9.9° (at 1.32 s) to catch the forward-tipped body; it travels 0.231 m, comes
# back, and settles (|speed| < 0.02 m/s, |pitch change| < 0.5°) 4.29 s after the push began, 1 mm from
# where it stood. No safety trigger; both heels reach the sole's edge for 66 ms as the push ends
# (foot_lift_off at 1.250 s). scenarios/README.md, "Scenarios" and "Disturbances".
name: I-push-standstill
description: A 100 N, 0.2 s push on the rider's back at standstill; the vehicle rolls to keep its balance and comes back to rest
duration_s: 7

subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver:
  model: segmented
  motion: ../motions/still.yaml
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

# For the driver-assigned set-point (scenario C): lean forward for 5 s to accelerate, stand, then
# lean back for 4 s to slow down. Same joint moves as lean-forward.yaml and lean-back.yaml.
description: Lean forward at t = 1 s, stand at 7.5 s, lean back at 9 s, stand at 14.5 s
joints:
  elbow:
    - hold: {duration_s: 1}
    - smooth_step: {duration_s: 1.5, to_deg: 25}
    - hold: {duration_s: 3.5}
    - smooth_step: {duration_s: 1.5, to_deg: 0}
    - hold: {duration_s: 1.5}
    - smooth_step: {duration_s: 1.5, to_deg: -20}
    - hold: {duration_s: 2.5}
    - smooth_step: {duration_s: 1.5, to_deg: 0}
  hip:
    - hold: {duration_s: 1}
    - smooth_step: {duration_s: 1.5, to_deg: 12}
    - hold: {duration_s: 3.5}
    - smooth_step: {duration_s: 1.5, to_deg: 0}
    - hold: {duration_s: 1.5}
    - smooth_step: {duration_s: 1.5, to_deg: -8}
    - hold: {duration_s: 2.5}
    - smooth_step: {duration_s: 1.5, to_deg: 0}

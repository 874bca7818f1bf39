# A deliberate, slow crouch (as for hard braking, paper section IV): knees and hips bend together
# over 1.5 s from t = 2 s and stay bent.
description: Slow crouch from t = 2 s over 1.5 s, held
joints:
  knee:
    - hold: {duration_s: 2}
    - smooth_step: {duration_s: 1.5, to_deg: 30}
  hip:
    - hold: {duration_s: 2}
    - smooth_step: {duration_s: 1.5, to_deg: 30}
  elbow:
    - hold: {duration_s: 2}
    - smooth_step: {duration_s: 1.5, to_deg: 15}

# A panic crouch for the detector studies (scenarios/studies/detector-detection.yaml): at t = 3 s knees
# and hips bend by 25° in 0.3 s (minimum-jerk), elbows by 10°, as motions/panic-crouch.yaml (25° in 0.4 s
# at 12 s, the paper's Fig. 20) but early, so that a run is 5 s, and of another depth or speed.
description: Panic crouch at t = 3 s, 25° in 0.3 s
joints:
  knee:
    - hold: {duration_s: 3}
    - smooth_step: {duration_s: 0.3, to_deg: 25}
  hip:
    - hold: {duration_s: 3}
    - smooth_step: {duration_s: 0.3, to_deg: 25}
  elbow:
    - hold: {duration_s: 3}
    - smooth_step: {duration_s: 0.3, to_deg: 10}

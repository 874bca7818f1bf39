# The rider leans forward to ask for speed and keeps leaning (the speed limiter's test:
# scenarios/tilt-back-speed-limit.yaml). Same joint moves as lean-forward.yaml, held to the end.
description: Lean forward from t = 1 s over 1.5 s and hold the lean
joints:
  elbow:
    - hold: {duration_s: 1}
    - smooth_step: {duration_s: 1.5, to_deg: 25}
  hip:
    - hold: {duration_s: 1}
    - smooth_step: {duration_s: 1.5, to_deg: 12}
  ankle_lean:                    # the whole body tilts forward about the braced ankles
    - hold: {duration_s: 1}
    - smooth_step: {duration_s: 1.5, to_deg: 5}

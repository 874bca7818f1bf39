# A sudden "panic" lowering at t = 12 s, as in the paper's Fig. 20 (section VI.D): knees and hips bend
# by 35° in 0.35 s. The body drops, then is caught by the legs: the force on the platform rises well
# past the safety threshold while the fall is stopped (Fig. 18).
description: Panic crouch at t = 12 s (paper Figs. 18-21)
joints:
  knee:
    - hold: {duration_s: 12}
    - smooth_step: {duration_s: 0.35, to_deg: 35}
  hip:
    - hold: {duration_s: 12}
    - smooth_step: {duration_s: 0.35, to_deg: 35}
  elbow:
    - hold: {duration_s: 12}
    - smooth_step: {duration_s: 0.35, to_deg: 20}

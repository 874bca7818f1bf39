# A sudden "panic" lowering at t = 12 s, as in the paper's Fig. 20 (section VI.D): knees and hips bend
# by 25° in 0.4 s (minimum-jerk), lowering the whole-body COM by about 0.1 m. The body first drops,
# unloading the platform, then is caught by the legs: the force on the platform rises past the
# safety threshold while the fall is stopped (Fig. 18). A faster or deeper crouch (35° in 0.35 s)
# nearly unloads the tires and makes the wheels slip; a slower one (0.5 s) stays under 150 N.
description: Panic crouch at t = 12 s (paper Figs. 18-21)
joints:
  knee:
    - hold: {duration_s: 12}
    - smooth_step: {duration_s: 0.4, to_deg: 25}
  hip:
    - hold: {duration_s: 12}
    - smooth_step: {duration_s: 0.4, to_deg: 25}
  elbow:
    - hold: {duration_s: 12}
    - smooth_step: {duration_s: 0.4, to_deg: 10}

# Cyclic knee/hip/elbow movement in the style of the paper's Fig. 11 (section VI.B, category B):
# after 2 s of standing, the driver bends and straightens rhythmically for 8 s, then stands again.
# Angles: flexion change from the reference posture [deg]; positive = more flexion.
description: Rhythmic knee bend with hip and elbow, 0.5 Hz, 8 s (paper Fig. 11 style)
joints:
  knee:
    - hold: {duration_s: 2}
    - sine: {duration_s: 8, amplitude_deg: 15, period_s: 2, phase_deg: 0, fade_s: 1}
  hip:
    - hold: {duration_s: 2}
    - sine: {duration_s: 8, amplitude_deg: 12, period_s: 2, phase_deg: 0, fade_s: 1}
  elbow:
    - hold: {duration_s: 2}
    - sine: {duration_s: 8, amplitude_deg: 10, period_s: 2, phase_deg: 0, fade_s: 1}

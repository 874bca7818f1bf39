# Detection of the panic crouch by each panic detector: four crouches at 3 s while riding at 1.5 m/s
# (scenarios/D-short-panic-crouch.yaml; knees and hips 20° in 0.4 s, 25° in 0.4 s as the paper's,
# 25° in 0.3 s, 30° in 0.5 s), for 10 women and 10 men from NHANES 2015-2018 (seed 2026, the riders of
# the false-alarm studies). No detector acts: each records its peak statistic and the time it would
# have fired, so the miss rate and the delay from the crouch's start (3 s) follow for every threshold
# from one run per rider and crouch (scenarios/studies/README.md, "Which panic detector?").
#
#   ridersim sweep scenarios/studies/detector-detection.yaml --jobs 1
name: detector-detection
description: Four panic crouches at 1.5 m/s over 20 riders, every panic detector recording
scenario: ../D-short-panic-crouch.yaml
grid:
  keys:
    driver.motion: [../motions/panic-crouch-at-3s-20deg-0.4s.yaml, ../motions/panic-crouch-at-3s-25deg-0.4s.yaml,
                    ../motions/panic-crouch-at-3s-25deg-0.3s.yaml, ../motions/panic-crouch-at-3s-30deg-0.5s.yaml]
population:
  model: ../../bodies/population/us-adults-nhanes.yaml
  sexes: [female, male]
  count_per_sex: 10
  seed: 2026

# The braking that follows a detected panic crouch: the crouches and riders of detector-detection.yaml
# with the recommended detector acting (relative rise, 20 % of the standing force; scenarios/studies/README.md, "Which panic
# detector?"), so that each detected crouch is braked to a stop: the chassis pitch while braking, the
# stopping distance and whether the stop holds, over the population (scenarios/studies/README.md, "Braking after a
# detected crouch").
#
#   ridersim sweep scenarios/studies/detector-braking.yaml --jobs 1
name: detector-braking
description: Four panic crouches at 1.5 m/s over 20 riders, the relative detector braking each to a stop
scenario: ../D-short-panic-crouch.yaml
expect_trigger: true                 # every run holds a crouch: a run without a trigger is missed
set:
  duration_s: 9                      # the stop (at most 6.8 s) and its 2 s hold check
  safety.enabled: true
  safety.detectors: "[relative]"
grid:
  keys:
    driver.motion: [../motions/panic-crouch-at-3s-20deg-0.4s.yaml, ../motions/panic-crouch-at-3s-25deg-0.4s.yaml,
                    ../motions/panic-crouch-at-3s-25deg-0.3s.yaml, ../motions/panic-crouch-at-3s-30deg-0.5s.yaml]
population:
  model: ../../bodies/population/us-adults-nhanes.yaml
  sexes: [female, male]
  count_per_sex: 10
  seed: 2026

# The trade-off of each panic detector in one study: the same 20 riders (10 women, 10 men from NHANES,
# seed 2026, the riders of the other detector studies) ride at 1.5 m/s standing still on the platform
# (normal riding) and with the paper's panic crouch at 3 s (25° in 0.4 s), no detector acting. The
# study's report.html plots, per detector, the share of each group's runs that would fire against the
# threshold: the still riders' curve is the false-alarm rate, the crouching riders' the detection
# rate (scenarios/studies/README.md, "Which panic detector?").
#
#   ridersim sweep scenarios/studies/detector-tradeoff.yaml --jobs 1
name: detector-tradeoff
description: Riding still and the paper's panic crouch at 1.5 m/s over 20 riders, every panic detector recording
scenario: ../D-short-panic-crouch.yaml
grid:
  keys:
    driver.motion: [../motions/still.yaml, ../motions/panic-crouch-at-3s-25deg-0.4s.yaml]
population:
  model: ../../bodies/population/us-adults-nhanes.yaml
  sexes: [female, male]
  count_per_sex: 10
  seed: 2026

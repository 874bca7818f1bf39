# False alarms of the panic detectors in normal riding, E: a 30 °/s turn at 1.5 m/s (4-9 s), for the
# population of the detection study (10 women and 10 men from NHANES 2015-2018, seed 2026). Every
# detector only records (safety.enabled false): each run gives every detector's peak statistic, so a
# detector with threshold x fires in a run exactly when x <= that peak, for every x at once (scenarios/studies/README.md,
# "Which panic detector?").
#
#   ridersim sweep scenarios/studies/detector-false-alarms-e.yaml --jobs 1
name: detector-false-alarms-e
description: "False alarms in normal riding, E: a 30 °/s turn at 1.5 m/s (4-9 s)"
scenario: ../E-turn.yaml
set:
  duration_s: 9
  safety.enabled: false
  outputs.plots: false
  outputs.snapshots.times_s: []

population:
  model: ../../bodies/population/us-adults-nhanes.yaml
  sexes: [female, male]
  count_per_sex: 10
  seed: 2026


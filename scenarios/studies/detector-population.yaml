# Does the paper's 150 N platform-force detector catch the panic crouch of scenario D for every rider?
# Scenario D (a rider leaning to cruise at about 1.5 m/s, then crouching suddenly at 12 s) for 100 women
# and 100 men drawn from the US adult population (NHANES 2015-2018: stature, and body mass correlated
# with it; bodies/population/us-adults-nhanes.yaml), statures limited to 1.45-2.05 m, the range the
# vehicle's handlebar fits.
#
#   ridersim sweep scenarios/studies/detector-population.yaml            # every local core
#   mpirun -n 64 ridersim sweep scenarios/studies/detector-population.yaml
#
# Outputs in out/detector-population/: sweep.csv (one row per rider), plots/map.png (the outcome over
# stature x mass), report.html. About 4 s of one core per rider.
name: detector-population
description: Scenario D (panic crouch, 150 N detector) over 200 riders of the US adult population
scenario: ../D-panic-crouch-safety.yaml
expect_trigger: true                 # every run holds the crouch: a run without a trigger is missed
population:
  model: ../../bodies/population/us-adults-nhanes.yaml
  sexes: [female, male]
  count_per_sex: 100
  seed: 2026

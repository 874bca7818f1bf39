# Scenario D (the paper's posture) and D-upright for 18 subjects each: 1.50, 1.75 and 2.00 m by 45, 70
# and 120 kg, both sexes, de Leva's table (so that the sexes differ). Does the 150 N detector catch
# the crouch, how far does the vehicle take to stop, and how far does it pitch while braking, for
# riders far from the paper's 70 kg? The table in src/interface/README.md ("Across subjects") is this
# study's sweep.csv.
#
#   ridersim sweep scenarios/studies/across-subjects.yaml --jobs 2
name: across-subjects
description: Scenario D and D-upright for riders of 1.50-2.00 m and 45-120 kg, both sexes (de Leva)
cases:
  - name: paper posture
    scenario: ../D-panic-crouch-safety.yaml
  - name: upright
    scenario: ../D-upright-panic-crouch.yaml
set:
  subject.table: deleva
  outputs.plots: false
grid:
  keys:
    subject.height_m: [1.50, 1.75, 2.00]
    subject.mass_kg: [45, 70, 120]
    subject.sex: [female, male]

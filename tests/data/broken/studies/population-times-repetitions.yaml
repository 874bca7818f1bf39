# expect: status=2 key=grid message=more than the 100000 one study may have
# command: sweep {file} --out {out}
# A population of 2 × 5000 riders and 20 repetitions each: 200 000 runs.
name: broken-study
scenario: ../../../../scenarios/A-setpoint-still-driver.yaml
population:
  model: ../../../../bodies/population/us-adults-nhanes.yaml
  sexes: [female, male]
  count_per_sex: 5000
  seed: 1
repetitions: {count: 20}

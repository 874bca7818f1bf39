# expect: status=2 key=population.sexes[1] message=expected female or male, found 'other'
# command: sweep {file} --out {out}
name: broken-study
scenario: ../../../../scenarios/A-setpoint-still-driver.yaml
set:
  duration_s: 1.0
population: {model: ../../../../bodies/population/us-adults-nhanes.yaml, sexes: [female, other], count_per_sex: 2}

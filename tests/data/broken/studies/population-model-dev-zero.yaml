# expect: status=2 key=population.model message=is a device
# command: sweep {file} --out {out}
name: broken-study
scenario: ../../../../scenarios/A-setpoint-still-driver.yaml
set:
  duration_s: 1.0
population: {model: /dev/zero, sexes: [female], count_per_sex: 2}

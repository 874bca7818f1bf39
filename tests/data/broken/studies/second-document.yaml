# expect: status=2 message=a second YAML document
# command: sweep {file} --out {out}
name: broken-study
scenario: ../../../../scenarios/A-setpoint-still-driver.yaml
set:
  duration_s: 1.0
grid:
  keys:
    subject.mass_kg: [60, 75]
---
name: another study

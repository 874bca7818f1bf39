# expect: status=2 key=name message=not valid UTF-8
# command: sweep {file} --out {out}
name: "study Ã("
scenario: ../../../../scenarios/A-setpoint-still-driver.yaml
set:
  duration_s: 1.0
grid:
  keys:
    subject.mass_kg: [60, 75]

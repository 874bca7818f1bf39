# expect: status=2 in=--set key=subject.mass_kg message=found -70
# command: run {data}/scenarios/A-setpoint-still-driver.yaml --set subject.mass_kg=-70 --out {out}

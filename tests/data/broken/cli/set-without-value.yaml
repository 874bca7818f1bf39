# expect: status=2 in=- key=--set message=expected key=value
# command: run {data}/scenarios/A-setpoint-still-driver.yaml --set duration_s --out {out}

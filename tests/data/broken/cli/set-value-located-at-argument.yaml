# expect: status=2 in=--set key=setpoint.speed[0].hold.duration_s message=found 1e-9
# command: run {data}/scenarios/A-setpoint-still-driver.yaml --set setpoint.speed[0].hold.duration_s=1e-9 --out {out}

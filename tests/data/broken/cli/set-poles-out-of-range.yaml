# expect: status=2 in=--set key=controller.poles message=outside the range a design accepts
# command: run {data}/scenarios/A-setpoint-still-driver.yaml --set 'controller.poles=-5e3,-2,-3,-4' --out {out}

# expect: status=2 in=--set key=a message=unknown key
# command: run {data}/scenarios/A-setpoint-still-driver.yaml --set 'a.b.c.d.e.f=1' --out {out}
# The override creates 'a', which the scenario does not know: the complaint is the argument's, not the file's.

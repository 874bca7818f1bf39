# expect: status=2 in=--set key=safety.detectors message=leaves no panic detector to brake
# command: run {data}/scenarios/D-panic-crouch-safety.yaml --set 'safety.detectors=[]' --out {out}

# expect: status=2 in=- key=--out message=cannot create the output folder
# command: run {data}/scenarios/A-setpoint-still-driver.yaml --out {file}/out

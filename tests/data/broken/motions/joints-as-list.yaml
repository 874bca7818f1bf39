# expect: status=2 key=joints message=expected a map from joint names
# command: run {data}/scenarios/B-setpoint-moving-driver.yaml --set driver.motion={file} --out {out}
joints:
  - knee
  - hip

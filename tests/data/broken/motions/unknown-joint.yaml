# expect: status=2 key=joints.ankle message=unknown key; expected one of 'elbow', 'elbow_left'
# command: run {data}/scenarios/B-setpoint-moving-driver.yaml --set driver.motion={file} --out {out}
joints:
  ankle:
    - hold: {duration_s: 1}

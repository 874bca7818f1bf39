# expect: status=2 key=joints.knee_left message='knee' already sets both sides
# command: run {data}/scenarios/B-setpoint-moving-driver.yaml --set driver.motion={file} --out {out}
joints:
  knee:
    - hold: {duration_s: 1}
  knee_left:
    - hold: {duration_s: 1}

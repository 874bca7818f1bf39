# expect: status=2 key=joints.knee[0].hold.duration_s message=found -2
# command: run {data}/scenarios/B-setpoint-moving-driver.yaml --set driver.motion={file} --out {out}
joints:
  knee:
    - hold: {duration_s: -2}

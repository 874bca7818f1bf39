# expect: status=2 key=joints.knee[0].hold.duration_s message=expected a number in [0.001, 3600], found 1e300
# command: run {data}/scenarios/B-setpoint-moving-driver.yaml --set driver.motion={file} --out {out}
joints:
  knee:
    - hold: {duration_s: 1e300}

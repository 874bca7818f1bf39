# expect: status=2 key=joints.elbo_left message=did you mean 'elbow_left'?
# command: run {data}/scenarios/B-setpoint-moving-driver.yaml --set driver.motion={file} --out {out}
joints:
  elbo_left:
    - hold: {duration_s: 1}

# expect: status=2 key=joints.hip[0].wiggle message=unknown key
# command: run {data}/scenarios/B-setpoint-moving-driver.yaml --set driver.motion={file} --out {out}
joints:
  hip:
    - wiggle: {duration_s: 1}

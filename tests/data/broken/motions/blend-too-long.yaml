# expect: status=2 key=joints.hip[0].ramp.blend_s message=must be at most half the duration
# command: run {data}/scenarios/B-setpoint-moving-driver.yaml --set driver.motion={file} --out {out}
joints:
  hip:
    - ramp: {duration_s: 1, to_deg: 10, blend_s: 0.8}

# expect: status=2 key=joints.knee[0] message=expected one segment
# command: run {data}/scenarios/B-setpoint-moving-driver.yaml --set driver.motion={file} --out {out}
joints:
  knee:
    - {hold: {duration_s: 1}, ramp: {duration_s: 1, to_deg: 5}}

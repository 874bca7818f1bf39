# expect: status=2 key=joints.knee[0].table message=at least two points
# command: run {data}/scenarios/B-setpoint-moving-driver.yaml --set driver.motion={file} --out {out}
joints:
  knee:
    - table: {time_s: [0], angle_deg: [0]}

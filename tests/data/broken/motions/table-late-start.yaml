# expect: status=2 key=joints.knee[0].table.time_s message=must start at 0
# command: run {data}/scenarios/B-setpoint-moving-driver.yaml --set driver.motion={file} --out {out}
joints:
  knee:
    - table: {time_s: [0.5, 1], angle_deg: [0, 10]}

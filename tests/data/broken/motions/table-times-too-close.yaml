# expect: status=2 key=joints.knee[0].table.time_s message=times must increase by at least 0.001 s
# command: run {data}/scenarios/B-setpoint-moving-driver.yaml --set driver.motion={file} --out {out}
joints:
  knee:
    - table: {time_s: [0, 1e-9, 2], angle_deg: [0, 3, 5]}

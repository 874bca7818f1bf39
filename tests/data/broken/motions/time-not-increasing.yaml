# expect: status=2 key=joints.knee[0].table.time_s message=entry 2 (1 s) follows 2 s
# command: run {data}/scenarios/B-setpoint-moving-driver.yaml --set driver.motion={file} --out {out}
joints:
  knee:
    - table: {time_s: [0, 2, 1], angle_deg: [0, 10, 5]}

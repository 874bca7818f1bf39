# expect: status=2 key=joints.knee[0].table.time_s[1] message=found .nan
# command: run {data}/scenarios/B-setpoint-moving-driver.yaml --set driver.motion={file} --out {out}
joints:
  knee:
    - table: {time_s: [0, .nan, 2], angle_deg: [0, 3, 5]}

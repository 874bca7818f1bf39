# expect: status=2 key=joints.hip[1].table.time_s message=times must increase
# command: run {data}/scenarios/B-setpoint-moving-driver.yaml --set driver.motion={file} --out {out}
joints:
  hip:
    - hold: {duration_s: 1}
    - table: {time_s: [0, 1, 1], angle_deg: [0, 10, 5]}

# expect: status=2 key=joints.elbow[0].table message=time_s has 3 entries but angle_deg has 2
# command: run {data}/scenarios/B-setpoint-moving-driver.yaml --set driver.motion={file} --out {out}
joints:
  elbow:
    - table: {time_s: [0, 1, 2], angle_deg: [0, 10]}

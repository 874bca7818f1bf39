# expect: status=2 key=description message=not valid UTF-8
# command: run {data}/scenarios/B-setpoint-moving-driver.yaml --set driver.motion={file} --out {out}
description: "crouch € slowly"
joints:
  knee:
    - hold: {duration_s: 2}

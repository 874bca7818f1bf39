# expect: status=2 message=a second YAML document
# command: run {data}/scenarios/B-setpoint-moving-driver.yaml --set driver.motion={file} --out {out}
joints:
  knee:
    - hold: {duration_s: 2}
---
joints:
  hip:
    - hold: {duration_s: 2}

# expect: status=2 key=joints.knee[0].sine.amplitude_deg message=expected a number in [-150, 150], found 200
# command: run {data}/scenarios/B-setpoint-moving-driver.yaml --set driver.motion={file} --out {out}
joints:
  knee:
    - sine: {duration_s: 4, amplitude_deg: 200, period_s: 1}

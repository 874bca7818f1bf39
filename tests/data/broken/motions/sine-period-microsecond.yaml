# expect: status=2 key=joints.knee[0].sine.period_s message=expected a number in [0.05, 3600], found 1e-6
# command: run {data}/scenarios/B-setpoint-moving-driver.yaml --set driver.motion={file} --out {out}
joints:
  knee:
    - sine: {duration_s: 2, amplitude_deg: 5, period_s: 1e-6}

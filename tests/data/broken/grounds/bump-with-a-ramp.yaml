# expect: status=2 key=features[0].ramp_deg
# command: run {data}/scenarios/G-kerb-3cm.yaml --out {out} --set ground={file}
# A bump is smooth already: ramps are a step's and a pothole's.
name: broken
features:
  - {shape: bump, x_m: 4, length_m: 0.5, height_m: 0.03, ramp_deg: 30}

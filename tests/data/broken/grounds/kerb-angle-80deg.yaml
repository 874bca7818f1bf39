# expect: status=2 key=features[0].angle_deg message=expected a number in [-75, 75], found 80
# command: run {data}/scenarios/G-kerb-3cm.yaml --out {out} --set ground={file}
# An edge at 80° to the across-path direction runs nearly along the path.
name: broken
features:
  - {shape: step, x_m: 4, height_m: 0.03, angle_deg: 80}

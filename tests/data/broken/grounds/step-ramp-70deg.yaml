# expect: status=2 key=features[0].ramp_deg message=expected a number in (0, 60], found 70
# command: run {data}/scenarios/G-kerb-3cm.yaml --out {out} --set ground={file}
# A 70° ramp is a sharp edge to the wheel: leave ramp_deg out for one.
name: broken
features:
  - {shape: step, x_m: 4, height_m: 0.03, ramp_deg: 70}

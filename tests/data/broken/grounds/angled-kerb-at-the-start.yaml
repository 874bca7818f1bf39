# expect: status=2 key=features[0].x_m message=a feature must lie beyond 1 m of it
# command: run {data}/scenarios/G-kerb-3cm.yaml --out {out} --set ground={file}
# At 45° a kerb crossing the centre line at 1.5 m passes under the start's square (|x|, |z| <= 1 m).
name: broken
features:
  - {shape: step, x_m: 1.5, height_m: 0.03, angle_deg: 45}

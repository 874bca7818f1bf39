# expect: status=2 key=features[0].x_m message=a feature must lie beyond 1 m of it
# command: run {data}/scenarios/G-kerb-3cm.yaml --out {out} --set ground={file}
# At 45° a kerb crossing the centre line at 0.6 m passes behind the start (x = -0.4 m at z = -1 m)
# within the start's square (|x|, |z| <= 1 m): it is not a kerb ahead to start at.
name: broken
features:
  - {shape: step, x_m: 0.6, height_m: 0.03, angle_deg: 45}

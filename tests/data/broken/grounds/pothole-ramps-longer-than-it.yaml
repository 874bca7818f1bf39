# expect: status=2 key=features[0].exit_ramp_deg message=exceed the pothole's length 0.08 m
# command: run {data}/scenarios/G-kerb-3cm.yaml --out {out} --set ground={file}
# 5 cm in and 5 cm out at 45° do not fit in an 8 cm pothole.
name: broken
features:
  - {shape: pothole, x_m: 4, length_m: 0.08, depth_m: 0.05, entry_ramp_deg: 45, exit_ramp_deg: 45}

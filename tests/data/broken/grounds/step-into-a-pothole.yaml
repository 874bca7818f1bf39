# expect: status=2 key=features message=the features add up to a 0.2 m change of height
# command: run {data}/scenarios/G-kerb-3cm.yaml --out {out} --set ground={file}
# A 0.1 m deep pothole ending where a 0.1 m step up begins: the wheel climbs 0.2 m at its far rim.
name: pothole then kerb
features:
  - {shape: pothole, x_m: 4, length_m: 0.5, depth_m: 0.1}
  - {shape: step, x_m: 4.5, height_m: 0.1}

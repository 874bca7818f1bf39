# expect: status=2 key=features message=the features add up to a 0.3 m change of height
# command: run {data}/scenarios/G-kerb-3cm.yaml --out {out} --set ground={file}
# Three 0.1 m steps at one station: each within the 0.15 m a feature may have, together a 0.3 m wall.
name: a wall of steps
features:
  - {shape: step, x_m: 4, height_m: 0.1}
  - {shape: step, x_m: 4, height_m: 0.1}
  - {shape: step, x_m: 4, height_m: 0.1}

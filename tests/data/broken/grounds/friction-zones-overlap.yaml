# expect: status=2 key=friction_zones[1].x_m message=overlaps friction zone 0
# command: run {data}/scenarios/H-wet-patch.yaml --out {out} --set ground={file}
name: two wet patches on top of each other
friction_zones:
  - {name: wet, x_m: [2, 6], mu_static: 0.3, mu_dynamic: 0.25}
  - {name: icy, x_m: [5, 8], mu_static: 0.1, mu_dynamic: 0.08}

# Scenario G: a 6 cm kerb across the path at x = 4 m (see kerb-3cm.yaml).
name: 6 cm kerb at 4 m
features:
  - {shape: step, x_m: 4, height_m: 0.06}

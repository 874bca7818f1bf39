# Scenario G: a 3 cm kerb across the path at x = 4 m (src/ground/ground_spec.h, src/ground/README.md, "Ground: slopes,
# friction zones, kerbs"). A step is a sharp edge: the tire meets its corner (the push points from the corner
# to the wheel centre) until the wheel stands on the top.
name: 3 cm kerb at 4 m
features:
  - {shape: step, x_m: 4, height_m: 0.03}

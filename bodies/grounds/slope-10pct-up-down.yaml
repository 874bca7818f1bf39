# Scenario F: level, 10 % up for 10 m, 10 % down for 10 m, level again (src/ground/ground_spec.h).
# Ground's x is the distance along the path [m] (the vehicle starts at x = 0), y up, z to the right.
#
# grade: the longitudinal grade [%] at points x_m, linear between them and constant beyond the ends;
# the height is its integral, 0 at x = 0. The 2 m changes of grade are vertical curves, as a ramp or
# a road is built (a kink would be a sharp edge under the wheel).
name: 10 % up, then 10 % down
grade:
  x_m:     [0, 3, 5, 14, 18, 27, 29]
  percent: [0, 0, 10, 10, -10, -10, 0]
# Other keys a ground file may have (all optional):
#   cross_slope: {x_m: [...], percent: [...]}   # height gain to the right [% of the distance in z]
#   friction_zones: [{name: ..., x_m: [from, to], z_m: [from, to], mu_static: ..., mu_dynamic: ...}]
#   features: [{shape: step, x_m: ..., height_m: ..., z_m: [from, to], angle_deg: ..., ramp_deg: ...},
#              {shape: pothole, x_m: ..., length_m: ..., depth_m: ..., entry_ramp_deg: ..., exit_ramp_deg: ...},
#              {shape: bump, x_m: ..., length_m: ..., height_m: ...}]

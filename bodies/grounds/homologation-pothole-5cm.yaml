# eKFV type-approval track (Elektrokleinstfahrzeuge-Verordnung, Annex, section 2.3/2.4): "a 5 cm deep
# 1 m x 1 m pothole with a 45° exit ramp". From x = 4 m to 5 m along the path and 1 m across it
# (z from -0.5 m to 0.5 m: both wheels, 0.52 m apart, drop in), a sharp entry rim and an exit rising
# at 45°: the 5 cm climb out takes the last 5 cm of its length.
name: eKFV 5 cm pothole, 1 m x 1 m, 45 degree exit
features:
  - {shape: pothole, x_m: 4, length_m: 1, depth_m: 0.05, z_m: [-0.5, 0.5], exit_ramp_deg: 45}

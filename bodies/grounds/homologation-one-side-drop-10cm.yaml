# eKFV type-approval track (Elektrokleinstfahrzeuge-Verordnung, Annex, section 2.3/2.4): "a one-sided
# 10 cm drop over 1 m". A 10 cm deep dip under the right wheel only (z from 0 to 2 m: the right wheel
# runs at z = +0.26 m, the left at -0.26 m), 1 m long from x = 4 m, with sharp rims: the right wheel
# drops 10 cm and climbs the same back out while the left one stays on the road.
name: eKFV one-sided 10 cm drop over 1 m
features:
  - {shape: pothole, x_m: 4, length_m: 1, depth_m: 0.10, z_m: [0, 2]}

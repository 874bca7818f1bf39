# eKFV type-approval track (Elektrokleinstfahrzeuge-Verordnung, Annex, section 2.3/2.4): "a 3 cm kerb
# driven upward at 45° to the path". A sharp 3 cm step whose edge is the line x = 4 m + z·tan(45°)
# (angle_deg from the across-path direction; positive: farther ahead on the right): the left wheel
# (z = -0.26 m) meets it at x = 3.74 m, the right one (z = +0.26 m) at 4.26 m, a track width later.
name: eKFV 3 cm kerb at 45 degrees
features:
  - {shape: step, x_m: 4, height_m: 0.03, angle_deg: 45}

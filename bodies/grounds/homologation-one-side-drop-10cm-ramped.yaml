# The eKFV one-sided drop read as a ramped lowering, beside homologation-one-side-drop-10cm.yaml's
# sharp-rimmed pit: under the right wheel only (z from 0 to 2 m), the road falls 10 cm over 1 m
# (5.72°, a 10 % grade) from x = 4 m and rises back over the next 1 m. The annex names its element 1
# a "Vertiefung" with vertical walls and element 3 an "einseitige Absenkung" of a stretch of the path
# without, in the part of its text found, giving the profile; this file is the gentlest reading of
# "10 cm over 1 m" (src/control/README.md, "The one-sided 10 cm drop").
name: eKFV one-sided 10 cm drop, read as a 10 % ramp down and up
features:
  - {shape: pothole, x_m: 4, length_m: 2, depth_m: 0.10, z_m: [0, 2], entry_ramp_deg: 5.72, exit_ramp_deg: 5.72}

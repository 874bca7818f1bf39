# eKFV type-approval track (Elektrokleinstfahrzeuge-Verordnung, Annex, section 2.3/2.4): "a 3 cm kerb
# driven upward at 90° to the path". A sharp 3 cm step across the whole path at x = 4 m: both wheels
# meet its corner at once (src/ground/ground_spec.h, src/ground/README.md, "Ground: slopes, friction zones, kerbs").
name: eKFV 3 cm kerb at 90 degrees
features:
  - {shape: step, x_m: 4, height_m: 0.03}

# eKFV type-approval track (Elektrokleinstfahrzeuge-Verordnung, Annex, section 2.3/2.4): "a 2 cm step
# down". A sharp 2 cm drop across the path at x = 4 m.
name: eKFV 2 cm step down
features:
  - {shape: step, x_m: 4, height_m: -0.02}

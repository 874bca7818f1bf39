# eKFV type-approval track (Elektrokleinstfahrzeuge-Verordnung, Annex, section 2.3): "a 3 cm kerb
# driven upward from standstill, the wheel touching it". A sharp 3 cm step across the path just in
# front of the wheels at rest: the rim of a 0.22 m wheel standing on its static deflection comes down
# to 3 cm at 0.1146 m ahead of the axle under a 70 kg rider and at 0.1165 m under a 130 kg one (the
# deflection grows with the load), so at 0.117 m the corner is 2.4 mm (70 kg) to 0.5 mm (130 kg) in
# front of the rim. A kerb closer than the rim at rest is refused (src/sim/start_clearance.h).
name: eKFV 3 cm kerb touched from standstill
features:
  - {shape: step, x_m: 0.117, height_m: 0.03}

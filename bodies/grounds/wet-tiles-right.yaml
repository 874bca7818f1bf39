# Scenario H: a patch of wet tiles under the right wheel only (z > 0: the right wheel runs at
# z = +0.26 m, the left at -0.26 m), from the start to x = 5 m, and a wet stretch across the whole
# path from 8.5 m to 15 m for the braking.
#
# Friction: the tire set's dry-asphalt mu_s 0.95 / mu_d 0.75 (bodies/vehicle.yaml) elsewhere.
# Peak and sliding coefficients of tire on road are about 0.8-0.9 / 0.75 dry, 0.5-0.7 / 0.45-0.6 wet,
# 0.2 / 0.15 on packed snow and 0.1 / 0.07 on ice (J. Y. Wong, Theory of Ground Vehicles, Table 1.3).
# Wet glazed tiles are slipperier than wet asphalt: 0.3 / 0.25 here, an estimate between wet asphalt
# and snow.
name: wet tiles under the right wheel, then across the path
friction_zones:
  - {name: wet tiles (right wheel), x_m: [-0.5, 5], z_m: [0, 2], mu_static: 0.3, mu_dynamic: 0.25}
  - {name: wet tiles (both wheels), x_m: [8.5, 15], mu_static: 0.3, mu_dynamic: 0.25}

# expect: status=2 key=variants.any.rows.forearm.radii_of_length[1] message=expected a number in [0.001, 5], found 0
# command: scale --height 1.75 --mass 70 --table {file}
name: winter
format: segment-table
title: Dempster (1955) via Winter (2009), lengths from Drillis & Contini (1966)
population:
  description: >-
    8 male cadavers (Dempster 1955); Winter states no height or mass range. The proportions are used
    for both sexes, as Winter does.
  sexes: [male, female]
  plausible_height_m: [1.45, 2.05]
  plausible_mass_kg: [40, 130]
  plausible_bmi: [17, 35]
variants:
  any:
    kind: proportional
    rows:
      foot:
        mass_fraction: 0.0145
        foot_length_of_stature: 0.152
        axis: [ankle, metatarsal_head]
        com_fraction: 0.50
        com_from: first
        radii_of_length: [0.216, 0.475, 0.475]
      calf:
        mass_fraction: 0.0465
        length_of_stature: 0.246
        com_fraction: 0.433
        com_from: proximal
        radii_of_length: [0.302, 0.1044, 0.302]
      thigh:
        mass_fraction: 0.100
        length_of_stature: 0.245
        com_fraction: 0.433
        com_from: proximal
        radii_of_length: [0.323, 0.1475, 0.323]
      upper_arm:
        mass_fraction: 0.028
        length_of_stature: 0.186
        com_fraction: 0.436
        com_from: proximal
        radii_of_length: [0.322, 0.1374, 0.322]
      forearm:
        mass_fraction: 0.016
        length_of_stature: 0.146
        com_fraction: 0.430
        com_from: proximal
        radii_of_length: [0.303, 0, 0.303]
      hand:
        mass_fraction: 0.006
        length_of_stature: 0.0495
        com_fraction: 0.506
        com_from: proximal
        radii_of_length: [0.297, 0.401, 0.297]
      pelvis:
        mass_fraction: 0.142
        length_of_stature: 0.0837
        com_fraction: 0.105
        com_from: distal
        radii_of_length: [0.615, 0.587, 0.551]
      torso:
        mass_fraction: 0.355
        length_of_stature: 0.2043
        com_fraction: 0.63
        com_from: distal
        radii_of_length: [0.4406, 0.3001, 0.3786]
      head_neck:
        mass_fraction: 0.081
        length_of_stature: 0.118
        com_fraction: 1.000
        com_from: proximal
        radii_of_length: [0.495, 0.3086, 0.495]
    segments:
      head_neck: [head_neck]
      torso: [torso]
      pelvis: [pelvis]
      upper_arm: [upper_arm]
      forearm: [forearm]
      hand: [hand]
      thigh: [thigh]
      calf: [calf]
      foot: [foot]

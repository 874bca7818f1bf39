# expect: status=2 key=variants.male.rows.head_neck.inertia_kgcm2.y[1] message=found .nan
# command: scale --height 1.75 --mass 70 --table {file}
name: zatsiorsky
format: segment-table
title: Zatsiorsky & Seluyanov (1983) regressions, men; geometry from de Leva (1996)
population:
  description: >-
    100 young adult Caucasian men (physical-education students) measured by gamma-ray scanning,
    mean 1.741 m and 73.0 kg.
  sexes: [male]
  plausible_height_m: [1.65, 1.85]
  plausible_mass_kg: [60, 90]
  plausible_bmi: [19, 28]
variants:
  male:
    kind: regression
    reference_stature_mm: 1741
    sample_mass_kg: 73.0
    rows:
      head_neck:
        length_mm: 242.9
        com_fraction: 0.5002
        com_from: distal
        mass_kg: [1.296, 0.0171, 0.0143]
        inertia_kgcm2: {x: [-78, 1.171, 1.519], y: [61.6, .nan, 0.0814], z: [-112, 1.43, 1.73]}
      upper_trunk:
        length_mm: 170.7
        com_fraction: 0.2999
        com_from: distal
        mass_kg: [8.2144, 0.1862, -0.0584]
        inertia_kgcm2: {x: [81.2, 36.73, -5.97], y: [561, 36.03, -9.98], z: [367, 18.3, -5.73]}
      middle_trunk:
        length_mm: 215.5
        com_fraction: 0.4502
        com_from: distal
        mass_kg: [7.181, 0.2234, -0.0663]
        inertia_kgcm2: {x: [618.5, 39.8, -12.87], y: [1501, 43.14, -19.8], z: [263, 26.7, -8.0]}
      lower_trunk:
        length_mm: 145.7
        com_fraction: 0.6115
        com_from: distal
        mass_kg: [-7.498, 0.0976, 0.04896]
        inertia_kgcm2: {x: [-1568, 12, 7.741], y: [-775, 14.7, 1.685], z: [-934, 11.8, 3.44]}
      upper_arm:
        length_mm: 281.7
        com_fraction: 0.5772
        com_from: proximal
        mass_kg: [0.250, 0.03012, -0.0027]
        inertia_kgcm2: {x: [-250.7, 1.56, 1.512], y: [-16.9, 0.662, 0.0435], z: [-232, 1.525, 1.343]}
      forearm:
        length_mm: 268.9
        com_fraction: 0.4574
        com_from: proximal
        mass_kg: [0.3185, 0.01445, -0.00114]
        inertia_kgcm2: {x: [-64, 0.95, 0.34], y: [5.66, 0.306, -0.088], z: [-67.9, 0.855, 0.376]}
      hand:
        length_mm: 86.2
        com_fraction: 0.7900
        com_from: proximal
        mass_kg: [-0.1165, 0.0036, 0.00175]
        inertia_kgcm2: {x: [-19.5, 0.17, 0.116], y: [-6.26, 0.0762, 0.0347], z: [-13.68, 0.088, 0.092]}
      thigh:
        length_mm: 422.2
        com_fraction: 0.4095
        com_from: proximal
        mass_kg: [-2.649, 0.1463, 0.0137]
        inertia_kgcm2: {x: [-3557, 31.7, 18.61], y: [-13.5, 11.3, -2.28], z: [-3690, 32.02, 19.24]}
      calf:
        length_mm: 434.0
        com_fraction: 0.4459
        com_from: proximal
        mass_kg: [-1.592, 0.0362, 0.0121]
        inertia_kgcm2: {x: [-1105, 4.59, 6.63], y: [-70.5, 1.134, 0.3], z: [-1152, 4.594, 6.815]}
      foot:
        foot_length_mm: 258.1
        axis: [heel, toe]
        com_fraction: 0.4415
        com_from: first
        mass_kg: [-0.829, 0.0077, 0.0073]
        inertia_kgcm2: {x: [-15.48, 0.144, 0.088], y: [-100, 0.480, 0.626], z: [-97.09, 0.414, 0.614]}
    segments:
      head_neck: [head_neck]
      torso: [middle_trunk, upper_trunk]
      pelvis: [lower_trunk]
      upper_arm: [upper_arm]
      forearm: [forearm]
      hand: [hand]
      thigh: [thigh]
      calf: [calf]
      foot: [foot]

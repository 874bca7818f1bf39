# Dempster's segment parameters as tabulated by Winter.
#
# Winter DA (2009) Biomechanics and Motor Control of Human Movement, 4th ed., Wiley, Table 4.1 (data
# of Dempster WT 1955, Space requirements of the seated operator, WADC TR-55-159) for masses, COM
# positions and radii of gyration; Fig. 4.1 (after Drillis R, Contini R 1966, Body segment
# parameters, NYU Tech. Rep. 1166.03) for segment lengths as fractions of stature H.
#
# This is the table the paper's Table III masses come from: every Table III mass is a fraction below
# times 70 kg, except the calf, printed 3.225 kg where 0.0465 x 70 = 3.255 kg (with 3.255 the 16
# masses sum to 70.000 kg, with 3.225 to 69.94 kg: a digit transposition in the paper).
#
# Winter gives one radius of gyration, about an axis perpendicular to the long axis; it is used for
# both transverse axes. He gives none about the long axis, and none at all for the thorax, abdomen
# and pelvis. Those radii are de Leva's (1996, Table 4, male; see deleva.yaml) in absolute terms at
# the same stature, re-expressed as fractions of the lengths used here; each is marked "de Leva".
# Every value's row is named below; derivations are given where a value is not printed as such.

name: winter
format: segment-table
title: Dempster (1955) via Winter (2009), lengths from Drillis & Contini (1966)
population:
  description: >-
    8 male cadavers (Dempster 1955); Winter states no height or mass range. The proportions are used
    for both sexes, as Winter does.
  sexes: [male, female]
  # Not in the source: adult statures and masses for which fixed proportions are a fair first
  # approximation (a judgement; the cadavers were elderly males of 52-83 years).
  plausible_height_m: [1.45, 2.05]
  plausible_mass_kg: [40, 130]
  plausible_bmi: [17, 35]

variants:
  any:
    kind: proportional
    rows:
      # --- lower limb ---
      foot:                        # lateral malleolus / head of metatarsal II
        mass_fraction: 0.0145
        foot_length_of_stature: 0.152      # D&C foot length, heel to toe (drawing, landmarks)
        axis: [ankle, metatarsal_head]     # COM and radii refer to this line (skeleton.yaml)
        com_fraction: 0.50
        com_from: first
        # x: about the long (heel-toe) axis, de Leva long radius 12.4 % x 258.1 mm / 1741 mm
        #    divided by the malleolus-metatarsal length here (0.0851 H); y, z: Winter 0.475.
        radii_of_length: [0.216, 0.475, 0.475]
      calf:                        # femoral condyles / medial malleolus
        mass_fraction: 0.0465
        length_of_stature: 0.246           # D&C knee height 0.285 H - ankle height 0.039 H
        com_fraction: 0.433
        com_from: proximal
        radii_of_length: [0.302, 0.1044, 0.302]   # y: de Leva 10.3 % x 434.0 mm / 1741 mm / 0.246
      thigh:                       # greater trochanter / femoral condyles
        mass_fraction: 0.100
        length_of_stature: 0.245           # D&C hip 0.530 H - knee 0.285 H
        com_fraction: 0.433
        com_from: proximal
        radii_of_length: [0.323, 0.1475, 0.323]   # y: de Leva 14.9 % x 422.2 / 1741 / 0.245
      # --- upper limb ---
      upper_arm:                   # glenohumeral axis / elbow axis
        mass_fraction: 0.028
        length_of_stature: 0.186           # D&C
        com_fraction: 0.436
        com_from: proximal
        radii_of_length: [0.322, 0.1374, 0.322]   # y: de Leva 15.8 % x 281.7 / 1741 / 0.186
      forearm:                     # elbow axis / ulnar styloid
        mass_fraction: 0.016
        length_of_stature: 0.146           # D&C
        com_fraction: 0.430
        com_from: proximal
        radii_of_length: [0.303, 0.128, 0.303]    # y: de Leva 12.1 % x 268.9 / 1741 / 0.146
      hand:                        # wrist axis / knuckle II of the middle finger
        mass_fraction: 0.006
        # D&C's hand length 0.108 H runs to the fingertip; Winter's hand ends at the knuckle.
        # Wrist-to-knuckle = 0.108 H x 86.2 / 187.9 (de Leva male WJC-MET3 over WJC-DAC3).
        length_of_stature: 0.0495
        com_fraction: 0.506
        com_from: proximal
        radii_of_length: [0.297, 0.401, 0.297]    # y: de Leva 40.1 % (same wrist-knuckle length)
      # --- trunk, head ---
      pelvis:                      # L4-L5 / greater trochanter
        mass_fraction: 0.142
        # Winter gives no height for L4-L5. Taken as de Leva's lower-trunk length (omphalion to
        # mid-hip, 145.7 mm of 1741 mm; the navel lies at the L3-L4 to L4-L5 level).
        length_of_stature: 0.0837
        com_fraction: 0.105                # from L4-L5, the top of our pelvis
        com_from: distal
        radii_of_length: [0.615, 0.587, 0.551]    # de Leva lower trunk (same length)
      torso:                       # C7-T1 / L4-L5 (Winter's thorax + abdomen)
        mass_fraction: 0.355
        length_of_stature: 0.2043          # D&C shoulder 0.818 H - hip 0.530 H - pelvis 0.0837 H
        com_fraction: 0.63                 # from C7-T1, the top of our torso
        com_from: distal
        # de Leva upper + middle trunk combined by the parallel-axis theorem (k = 156.7, 106.8,
        # 134.7 mm at 1741 mm) over this length (355.7 mm at 1741 mm).
        radii_of_length: [0.4406, 0.3001, 0.3786]
      head_neck:                   # C7-T1 and 1st rib / ear canal
        mass_fraction: 0.081
        # From C7 (taken at D&C's shoulder height 0.818 H) to the ear canal (taken at D&C's eye
        # height 0.936 H).
        length_of_stature: 0.118
        com_fraction: 1.000                # at the ear canal
        com_from: proximal
        # x, z: Winter 0.495; y: de Leva head long radius 26.1 % x 242.9 / 1741 / 0.118.
        radii_of_length: [0.495, 0.3086, 0.495]
    segments:                      # our segments, each from its rows (proximal to distal)
      head_neck: [head_neck]
      torso: [torso]
      pelvis: [pelvis]
      upper_arm: [upper_arm]
      forearm: [forearm]
      hand: [hand]
      thigh: [thigh]
      calf: [calf]
      foot: [foot]

# de Leva's adjustments of Zatsiorsky-Seluyanov's segment inertia parameters, men and women.
#
# de Leva P (1996) Adjustments to Zatsiorsky-Seluyanov's segment inertia parameters, J Biomech
# 29(9):1223-1230, Table 4. Masses in % of body mass, COM in % of the segment length from the first
# endpoint listed, radii of gyration in % of the segment length, lengths in mm at the sample's mean
# stature (scaled here by H / reference stature, as de Leva suggests when no joint-centre distances
# are measured). Values checked against four public copies; the female shank length is 432.3 mm
# (one copy prints 423.3, a transposition: only 432.3 gives the same COM distance from the knee for
# all three shank definitions).
#
# Rows used (de Leva landmark names): head + neck CERV-VERT (the alternative row, so that it
# includes the neck as Table III does); upper trunk SUPR-XYPH, middle trunk XYPH-OMPH, lower trunk
# OMPH-MIDH; upper arm SJC-EJC; forearm EJC-WJC; hand WJC-MET3; thigh HJC-KJC; shank KJC-LMAL (main
# row); foot HEEL-TTIP. Our torso (lumbar joint to neck base) is the middle + upper trunk, our
# pelvis the lower trunk: the lumbar joint is taken at the omphalion, the neck base and the shoulder
# joint centres at the suprasternale level.
#
# Radii are listed as [x, y, z] of our segment frames: de Leva's sagittal radius (about the
# antero-posterior axis) -> x, longitudinal -> y, transverse (medio-lateral) -> z; for the foot,
# longitudinal (heel-toe) -> x, sagittal -> y, transverse -> z.

name: deleva
format: segment-table
title: de Leva (1996) adjusted Zatsiorsky-Seluyanov parameters
population:
  description: >-
    Zatsiorsky and Seluyanov's sample, young adult Caucasian physical-education students measured
    by gamma-ray scanning: 100 men (mean 1.741 m, 73.0 kg) and 15 women (1.735 m, 61.9 kg).
  sexes: [male, female]
  # Not in the source (a judgement): about two standard deviations of young adults around the
  # sample means.
  plausible_height_m: [1.55, 1.95]
  plausible_mass_kg: [45, 110]
  plausible_bmi: [17, 32]

composition: &composition          # our segments from the rows, proximal to distal
  head_neck: [head_neck]
  torso: [middle_trunk, upper_trunk]
  pelvis: [lower_trunk]
  upper_arm: [upper_arm]
  forearm: [forearm]
  hand: [hand]
  thigh: [thigh]
  calf: [calf]
  foot: [foot]

variants:
  male:
    kind: proportional
    reference_stature_mm: 1741
    sample_mass_kg: 73.0
    rows:
      head_neck:    {mass_fraction: 0.0694, length_mm: 242.9, com_fraction: 0.5002, com_from: distal,   radii_of_length: [0.303, 0.261, 0.315]}
      upper_trunk:  {mass_fraction: 0.1596, length_mm: 170.7, com_fraction: 0.2999, com_from: distal,   radii_of_length: [0.716, 0.659, 0.454]}
      middle_trunk: {mass_fraction: 0.1633, length_mm: 215.5, com_fraction: 0.4502, com_from: distal,   radii_of_length: [0.482, 0.468, 0.383]}
      lower_trunk:  {mass_fraction: 0.1117, length_mm: 145.7, com_fraction: 0.6115, com_from: distal,   radii_of_length: [0.615, 0.587, 0.551]}
      upper_arm:    {mass_fraction: 0.0271, length_mm: 281.7, com_fraction: 0.5772, com_from: proximal, radii_of_length: [0.285, 0.158, 0.269]}
      forearm:      {mass_fraction: 0.0162, length_mm: 268.9, com_fraction: 0.4574, com_from: proximal, radii_of_length: [0.276, 0.121, 0.265]}
      hand:         {mass_fraction: 0.0061, length_mm: 86.2,  com_fraction: 0.7900, com_from: proximal, radii_of_length: [0.628, 0.401, 0.513]}
      thigh:        {mass_fraction: 0.1416, length_mm: 422.2, com_fraction: 0.4095, com_from: proximal, radii_of_length: [0.329, 0.149, 0.329]}
      calf:         {mass_fraction: 0.0433, length_mm: 434.0, com_fraction: 0.4459, com_from: proximal, radii_of_length: [0.255, 0.103, 0.249]}
      foot:         {mass_fraction: 0.0137, foot_length_mm: 258.1, axis: [heel, toe], com_fraction: 0.4415, com_from: first, radii_of_length: [0.124, 0.257, 0.245]}
    segments: *composition
  female:
    kind: proportional
    reference_stature_mm: 1735
    sample_mass_kg: 61.9
    rows:
      head_neck:    {mass_fraction: 0.0668, length_mm: 243.7, com_fraction: 0.4841, com_from: distal,   radii_of_length: [0.271, 0.261, 0.295]}
      upper_trunk:  {mass_fraction: 0.1545, length_mm: 142.5, com_fraction: 0.2077, com_from: distal,   radii_of_length: [0.746, 0.718, 0.502]}
      middle_trunk: {mass_fraction: 0.1465, length_mm: 205.3, com_fraction: 0.4512, com_from: distal,   radii_of_length: [0.433, 0.415, 0.354]}
      lower_trunk:  {mass_fraction: 0.1247, length_mm: 181.5, com_fraction: 0.4920, com_from: distal,   radii_of_length: [0.433, 0.444, 0.402]}
      upper_arm:    {mass_fraction: 0.0255, length_mm: 275.1, com_fraction: 0.5754, com_from: proximal, radii_of_length: [0.278, 0.148, 0.260]}
      forearm:      {mass_fraction: 0.0138, length_mm: 264.3, com_fraction: 0.4559, com_from: proximal, radii_of_length: [0.261, 0.094, 0.257]}
      hand:         {mass_fraction: 0.0056, length_mm: 78.0,  com_fraction: 0.7474, com_from: proximal, radii_of_length: [0.531, 0.335, 0.454]}
      thigh:        {mass_fraction: 0.1478, length_mm: 368.5, com_fraction: 0.3612, com_from: proximal, radii_of_length: [0.369, 0.162, 0.364]}
      calf:         {mass_fraction: 0.0481, length_mm: 432.3, com_fraction: 0.4416, com_from: proximal, radii_of_length: [0.271, 0.093, 0.267]}
      foot:         {mass_fraction: 0.0129, foot_length_mm: 228.3, axis: [heel, toe], com_fraction: 0.4014, com_from: first, radii_of_length: [0.139, 0.299, 0.279]}
    segments: *composition

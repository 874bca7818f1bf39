# The paper's driver exactly as printed: Righettini et al., "Human Driver Interaction with
# Self-Balancing Vehicles' Dynamics", Table III "Characteristics of the body segments".
#
# COM coordinates in mm in the paper's reference posture on the vehicle (x forward, y up with its
# origin on the wheel axle, z to the driver's right: left segments have z < 0), masses in kg,
# principal moments of inertia in kg*mm^2 about the segment COM. Values are copied verbatim,
# including the left/right differences of the printed table (R_Foot Jx 732 vs L_Foot 732.97; R_Hand
# 370 / 968 vs L_Hand 370.84 / 968.9) and the calf mass 3.225 kg, which should read 3.255 kg
# (0.0465 x 70 kg, Winter's fraction; with 3.225 the masses sum to 69.94 kg instead of 70).
#
# Table III gives no segment lengths or joint positions. To build a multibody driver from it, the
# segment geometry (lengths, joint centres, COM positions in the segment frames) is taken from the
# `geometry` table at `stature_m`; Table III supplies the masses and inertias.

name: paper
title: Table III of the paper (70 kg driver), unscaled
format: fixed-segments
geometry:
  table: winter
  stature_m: 1.75       # not printed; section 4 of the anthropometry notes puts it near 1.74 m
segments:
  Neck:       {com_mm: [-122, 1389, 0],    mass_kg: 1.701, inertia_kgmm2: [1400, 2100, 1700]}
  Head:       {com_mm: [-107, 1492, 0],    mass_kg: 3.969, inertia_kgmm2: [20100, 14800, 22900]}
  L_Hand:     {com_mm: [230, 1144, -192],  mass_kg: 0.420, inertia_kgmm2: [1200, 370.84, 968.9]}
  L_Forearm:  {com_mm: [62, 1064, -192],   mass_kg: 1.120, inertia_kgmm2: [7500, 1000, 7600]}
  L_UpperArm: {com_mm: [-86, 1163, -192],  mass_kg: 1.960, inertia_kgmm2: [10800, 2000, 11300]}
  R_UpperArm: {com_mm: [-86, 1163, 192],   mass_kg: 1.960, inertia_kgmm2: [10800, 2000, 11300]}
  R_Forearm:  {com_mm: [62, 1064, 192],    mass_kg: 1.120, inertia_kgmm2: [7500, 1000, 7600]}
  L_Thigh:    {com_mm: [-108, 752, -86],   mass_kg: 7,     inertia_kgmm2: [137600, 35000, 144400]}
  L_Foot:     {com_mm: [-64, 124, -79],    mass_kg: 1.015, inertia_kgmm2: [732.97, 4200, 4000]}
  L_Calf:     {com_mm: [-99, 401, -80],    mass_kg: 3.225, inertia_kgmm2: [51200, 5800, 52000]}
  R_Foot:     {com_mm: [-64, 124, 80],     mass_kg: 1.015, inertia_kgmm2: [732, 4200, 4000]}
  R_Hand:     {com_mm: [230, 1144, 192],   mass_kg: 0.420, inertia_kgmm2: [1200, 370, 968]}
  Torso:      {com_mm: [-126, 1163, 0],    mass_kg: 24.85, inertia_kgmm2: [411700, 259900, 299000]}
  Pelvis:     {com_mm: [-122, 950, 0],     mass_kg: 9.940, inertia_kgmm2: [79000, 71600, 90400]}
  R_Calf:     {com_mm: [-99, 401, 80],     mass_kg: 3.225, inertia_kgmm2: [51200, 5800, 52000]}
  R_Thigh:    {com_mm: [-108, 752, 86],    mass_kg: 7,     inertia_kgmm2: [137600, 35000, 144400]}

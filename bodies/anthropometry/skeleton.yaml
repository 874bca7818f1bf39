# Joint-centre layout shared by every segment table (bodies/anthropometry/*.yaml).
#
# The tables give each segment's mass, centre of mass (COM) along its long axis, radii of gyration
# and length. They do not say how far apart the hips and shoulders are, where the ankle sits on the
# foot, or how to split the head from the neck as the paper's Table III does. Those rules live here,
# as fractions of stature H, and are the same for every table.
#
# Frames: every segment frame has its origin at the segment's proximal joint centre (toward the
# pelvis; the pelvis origin is the midpoint of the hip joint centres) and axes parallel to Ground in
# the upright anatomical posture: x forward, y up, z to the subject's right.
#
# Sources: Winter DA (2009) Biomechanics and Motor Control of Human Movement, 4th ed., Fig. 4.1
# (after Drillis R, Contini R 1966, Body segment parameters, NYU Tech. Rep. 1166.03), "D&C" below;
# the paper (Righettini et al.), Table III.

# Half the distance between the hip joint centres. Table III puts the thigh, calf and foot COMs at
# |z| = 79-86 mm for a driver of about 1.75 m: 0.048 H = 84 mm. (D&C's hip width 0.191 H is the
# bitrochanteric breadth, outside the joint centres.)
hip_half_spacing_of_stature: 0.048

# Half the distance between the glenohumeral joint centres. Table III's arm segments are at
# |z| = 192 mm: 0.110 H = 192 mm at 1.75 m. D&C's shoulder width 0.259 H (biacromial) less about
# 40 mm per side from the acromion to the joint centre gives the same.
shoulder_half_spacing_of_stature: 0.110

# Height of the ankle joint centre above the sole (D&C ankle height 0.039 H).
ankle_height_of_stature: 0.039

# Landmarks of the foot in the foot frame (origin at the ankle joint centre), as fractions of the
# foot length L (heel to toe tip, given by each table) along x and of the ankle height above the
# sole along y. Not tabulated by the sources (a judgement from foot proportions): the lateral
# malleolus lies about a fifth of the foot length in front of the heel; the metatarsal heads (ball
# of the foot) at about 0.73 L from the heel, some 20 mm above the sole; the pternion (back of the
# heel) at about half the ankle height, the toe tip a little lower. With these, at 1.75 m Winter's
# foot COM (midway between malleolus and metatarsal II head) lies 44 mm above the sole and de
# Leva's (44 % of the way from heel to toe) 30 mm; Table III puts it 34 mm above the platform
# (124 mm above the axle, the platform top being 90 mm above it).
foot:
  heel_x_of_length: -0.20
  heel_height_of_ankle_height: 0.50
  toe_x_of_length: 0.80
  toe_height_of_ankle_height: 0.35
  metatarsal_head_x_of_length: 0.53
  metatarsal_head_height_of_ankle_height: 0.30

# Head and neck. The tables give one head + neck segment (Winter: C7-T1 to the ear canal; de Leva
# and Zatsiorsky: cervicale to vertex). Table III splits it 30 % neck / 70 % head (1.701 + 3.969 =
# 0.081 x 70 kg exactly), a split found in none of the tables. Rule used for every table:
#  - the neck is the lowest part of the combined segment, from the torso-neck joint (C7, at the top
#    of the torso) up to the head-neck joint, of length 0.052 H (D&C chin height 0.870 H less
#    shoulder height 0.818 H), with its COM at mid-length;
#  - the head keeps the combined segment's COM position and radii of gyration;
#  - the neck's radii of gyration are Table III's neck (k = 28.7, 35.1, 31.6 mm about x, y, z)
#    divided by the neck length at 1.75 m (91 mm): the paper's neck looks like a short cylinder.
#  - the head's length, from the head-neck joint to the vertex, is D&C's head height 0.130 H
#    (used for drawing only).
head_neck:
  neck_mass_share: 0.30
  neck_length_of_stature: 0.052
  neck_radii_of_length: [0.315, 0.386, 0.347]
  head_length_of_stature: 0.130

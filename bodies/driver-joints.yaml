# Passive stiffness and damping of the driver's unactuated joints (src/driver/passive_joints.h).
#
# The paper actuates only elbow, hip and knee; the other joints (ankle, lumbar, neck, head,
# shoulder, wrist) are three-axis balls. A real driver holds them with muscle tone; the model gives
# each a linear torsional spring-damper about the reference posture, per axis of the joint frame
# (x forward, y up along the segment, z to the right in the reference posture), plus a constant
# postural torque that makes the reference posture a static equilibrium (computed, not given here).
#
# Values are representative of the active (muscle-tone) joint stiffness reported for standing
# adults rather than taken from one study: quiet-standing ankle stiffness is of the order of the
# "gravitational stiffness" m*g*h of the body, 600-800 N*m/rad for both ankles together (Loram &
# Lakie 2002, J Physiol 545:1041; Winter et al. 1998, J Neurophysiol 80:1211), lower in
# inversion/eversion and about the long axis; trunk stiffness a few hundred N*m/rad (Cholewicki et
# al. 2000, Clin Biomech 15:666); neck tens of N*m/rad; shoulder and wrist a few to tens of N*m/rad
# in postural tasks. Damping is near critical for each segment's own inertia, so that the passive
# joints settle within a few tenths of a second instead of ringing.
#
# The values below are for the reference adult of `reference_subject`. Another subject's are scaled
# from them (PassiveJointParameters::forSubject): a joint's gravitational load, segment weight times
# lever arm, grows as body mass times height, and so does quiet-standing ankle stiffness (it stays
# near m*g*h, Loram & Lakie 2002), so every stiffness is multiplied by (m*h)/(m_ref*h_ref); the
# segments' inertia grows as m*h^2, so every damping is multiplied by (m/m_ref)*(h/h_ref)^1.5, which
# keeps each joint's damping ratio. Without the block the values hold for every subject as given.
# Unscaled, a 145 kg rider stood on joints half as stiff, relative to his weight, as a 70 kg one,
# and swayed with the vehicle after a braked stop (README, "Braking after a detected crouch").
reference_subject:
  body_mass_kg: 70
  body_height_m: 1.75

ankle:                          # only inversion/eversion and axial: dorsiflexion is braced
  stiffness_Nm_per_rad: [150, 60, 350]
  damping_Nms_per_rad: [5, 2, 10]
lumbar:
  stiffness_Nm_per_rad: [800, 300, 1000]
  damping_Nms_per_rad: [150, 40, 200]
neck:                           # torso - neck
  stiffness_Nm_per_rad: [40, 30, 40]
  damping_Nms_per_rad: [1.5, 1, 1.5]
head:                           # neck - head
  stiffness_Nm_per_rad: [30, 20, 30]
  damping_Nms_per_rad: [1, 0.7, 1]
shoulder:
  stiffness_Nm_per_rad: [60, 40, 60]
  damping_Nms_per_rad: [2, 1.5, 2]
wrist:
  stiffness_Nm_per_rad: [15, 10, 15]
  damping_Nms_per_rad: [0.3, 0.1, 0.3]

# The slow part of the postural control (src/driver/postural_adaptation.h): a person re-centres its
# grip over a second or so, the shoulders bringing the hands' load back to its set share (an
# estimate; Peterka's slow torque feedback in standing has a time constant of 10-20 s: Peterka 2002,
# J Neurophysiol 88:1097). The COM is kept over the feet by the ankles, which follow the knees and
# hips (src/driver/driver_model.h).
postural_control:
  hand_load_time_constant_s: 1.0

# The driver's reference posture on the vehicle: the pose at which every joint's coordinate q is 0
# and the passive joints are relaxed (src/driver/driver_posture.h).
#
# Sagittal joint angles in degrees; flexion (and ankle dorsiflexion) positive, 0 = upright
# anatomical posture. The feet stand flat on the platform, side by side with the legs in sagittal
# planes; the arms are not given angles: shoulders and elbows are solved so that the hand centres
# (the hand COMs) sit on the grips, with each elbow in the plane through shoulder and grip that
# contains `elbow_direction`.
#
# Chosen so that a 1.75 m subject of any shipped table, standing on bodies/vehicle.yaml's platform
# with the whole-body COM over the axle, has every segment COM within 10 % of the heights of the
# paper's Table III (measured from the axle) and the whole-body COM within 2 cm of Table III's
# 0.971 m (`ridersim scale --compare-paper` prints both). Table III's 351 mm between thigh and
# calf COMs needs deeply flexed knees: with straight legs it would be about 430 mm at 1.75 m.
# Resulting segment pitches (forward lean positive): shank 15 deg, thigh -45 deg (thigh sloping
# down to the knee), pelvis -15 deg (tilted back), torso 15 deg, neck and head 5 deg back of
# vertical (looking ahead).
ankle_dorsiflexion_deg: 15
knee_flexion_deg: 60
hip_flexion_deg: 30
lumbar_flexion_deg: 30
neck_flexion_deg: -20           # neck extended over the forward-leaning torso
head_flexion_deg: 0
elbow_direction: [-1, -1, 0]    # elbows down and back (stance frame: x forward, y up, z right)

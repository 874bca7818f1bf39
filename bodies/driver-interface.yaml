# How the driver meets the vehicle: the hands on the handlebar grips and the feet on the platform
# (src/interface/). Read by every segmented-driver scenario unless it names another file
# (`driver.interface`); `driver.hand_load_percent_bw` in a scenario overrides the standing share.

grip:
  # The hand is held on its grip by a spring-damper between the hand's centre and the grip centre,
  # per axis of the handlebar frame (x forward, y up, z to the right). It lumps what lies in series
  # between the two: the palm and finger tissue around the handle and the endpoint compliance of the
  # arm, since the model's elbow follows its prescribed angle rigidly. Endpoint stiffness of the
  # relaxed human arm holding a posture is a few hundred N/m (Mussa-Ivaldi, Hogan & Bizzi 1985,
  # J Neurosci 5:2732: roughly 100-800 N/m depending on direction and posture; Tsuji et al. 1995,
  # Biol Cybern 72:475: 200-600 N/m, viscosity 5-20 N*s/m); a light grip on a handlebar is at the
  # low end. An estimate within those ranges, the same in every direction, for the adult of
  # `reference_subject` below:
  stiffness_N_per_m: [200, 200, 200]
  damping_Ns_per_m: [10, 10, 10]
  # Another subject's grip is scaled from these (src/interface/interface_spec.h). Endpoint stiffness
  # is the arm's joint stiffness seen through its Jacobian, K_end = J^-T K_joint J^-1 (Mussa-Ivaldi
  # et al. 1985 above; Hogan 1985, "The mechanics of multi-joint posture and movement
  # control", Biol Cybern 52:315). The joints' stiffness grows as body mass times height and their
  # damping as m*h^1.5 (bodies/driver-joints.yaml), the Jacobian as arm length, i.e. as h: so the
  # endpoint stiffness is multiplied by (m/m_ref)/(h/h_ref) and its damping by (m/m_ref)/(h/h_ref)^0.5;
  # the torsional values below like the joints'. Larger and stronger arms are stiffer at the hand:
  # endpoint stiffness grows with the force the arm holds (Perreault, Kirsch & Crago 2001, Exp Brain
  # Res 141:312), and the load a rider's arm holds grows with its weight. With one value for every
  # rider the hands took a fixed 30-40 N of a crouch: 22 % of a 40 kg rider's inertial load, 9 % of a
  # 130 kg rider's.
  reference_subject:
    body_mass_kg: 70
    body_height_m: 1.75
  # The hand's orientation on the handle: a loose power grip resists rotation with a few N*m/rad
  # (estimate; the wrist's own postural stiffness is in bodies/driver-joints.yaml).
  torsional_stiffness_Nm_per_rad: 3
  torsional_damping_Nms_per_rad: 0.05
  # Beyond this load the hand lets go (event grip_release). A firm power grip on a 30-40 mm handle
  # slips at a push or pull of a few hundred newtons: maximal grip strength of adults is 300-500 N
  # (Mathiowetz et al. 1985, Arch Phys Med Rehabil 66:69) and skin on rubber has a friction
  # coefficient near 1, so a rider not bracing hard lets go at about 250 N (estimate).
  max_force_N: 250
  # What both hands together exert on the handlebar standing still, in percent of body weight:
  # riders of these vehicles hold the handlebar lightly and stand on their feet (a light grip:
  # at most 5 % down, no push or pull). The postural torques at the start are solved for it.
  standing_load_percent_bw: {down: 3, forward: 0}

feet:
  # Shoe sole on the platform's rubber mat: static friction 0.6-1.0 for rubber on rubber-soled
  # shoes on dry surfaces (e.g. Chang et al. 2001, Ergonomics 44:1217, review of slip resistance).
  # A foot whose shear exceeds friction times its normal force would slide (event foot_slip).
  friction_coefficient: 0.8
  # Sole width as a fraction of foot length (adult feet: breadth about 0.37-0.40 of length, e.g.
  # Hawes & Sovak 1994, Ergonomics 37:1213); with the heel and toe of the foot segment it bounds
  # where the centre of pressure can lie before a foot would roll onto an edge (event foot_lift_off).
  sole_width_of_foot_length: 0.38

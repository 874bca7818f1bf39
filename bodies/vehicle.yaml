# ridersim vehicle: the two-wheeled self-balancing vehicle of
#   P. Righettini, V. Lorenzi, B. Zappa, R. Strada, "Human Driver Interaction with Self-Balancing
#   Vehicles' Dynamics" (the paper; shared/seed in the project's design notes).
#
# Units are named in every key (converted to SI when the file is loaded). Values marked "paper" are
# printed in the paper; every other value says where it comes from.
#
# Frames: x forward, y up, z to the driver's right; the vehicle frame has its origin on the wheel
# axle, midway between the wheels, with the chassis upright (pitch 0).

name: Righettini et al. self-balancing vehicle prototype

# Gravity of the ground the vehicle stands on.
gravity_m_per_s2: 9.81          # the paper does not print g; 9.81 is Adams' usual model value

motor:                          # paper, Table I: Siboni 75PX mod. B14 PAM80, one per wheel
  rated_power_W: 780            # paper
  rated_torque_Nm: 6.8          # paper
  rated_speed_rpm: 2050         # paper; also the motor speed limit (about 4.0 m/s at the ground)
  # Not in the paper. Brushed permanent-magnet DC motors of this size are rated for short-time
  # (pulse) torques of 3-5 times the continuous rating before commutation and demagnetisation limit
  # them; 3x is the conservative end, and the current-controlled drive enforces it.
  peak_torque_Nm: 20.4
  # Not in the paper. Armature of an 80 mm-frame 0.75 kW iron-core DC motor (typically 3-6 kg·cm²)
  # plus the planetary gearbox's input stage (~0.5 kg·cm²), seen at the motor shaft. Through the
  # 11.8 reduction it adds 0.07 kg·m² per wheel, as much as the wheel itself. That halves the rate
  # of the tire's wheel-spin mode (b_slip/J_wheels, ~2300 1/s with it, ~4600 1/s without), which is
  # what lets explicit integrators take 1 ms steps (src/vehicle/README.md, "Tire slip and the paper's gains").
  rotor_inertia_kgm2: 5.0e-4
  # Not in the paper: the mass of that rotor, a solid cylinder of ~30 mm radius with the inertia
  # above (m = 2·J/r²). It is part of the chassis' mass (the motors sit in the base, Fig. 2); the
  # model only moves it into a body of its own, centred on the chassis' centre of mass.
  rotor_mass_kg: 1.1
  # Not in the paper. How the drive enforces the rated speed as a speed limit: the torque it allows
  # in the driving direction (torque and shaft speed of the same sign) falls linearly from the peak
  # torque to zero over this band below the rated speed, and is zero beyond it; braking torque is
  # always allowed. A band instead of a cut keeps the torque continuous in speed (a cut is a
  # discontinuity the integrator has to localise). 100 rpm is 5 % of the rated speed, the usual
  # proportional band of a drive's speed limiter.
  speed_limit_taper_rpm: 100

transmission:                   # paper, Table I
  gearbox_ratio: 10             # Apex PEII090-010 planetary gearbox
  belt_ratio: 1.18              # timing belt from the gearbox shaft to the wheel

wheel:                          # paper, Table IV (each wheel)
  mass_kg: 3
  spin_inertia_kgm2: 0.07       # about the axle
  radius_m: 0.22
  # Not in the paper: moment of inertia about a diameter. Thin-rim estimate J_spin/2 plus the
  # tire's width (m·w²/12, small).
  diameter_inertia_kgm2: 0.0365
  width_m: 0.08                 # not in the paper: tire width of 16-19" transporter tires (drawing only)

lumped:                         # paper, Table IV: chassis (base) and driver as one rigid body
  mass_kg: 89                   # M; the wheels are not included (eq. 9 counts them apart)
  inertia_kgm2: 30.19           # J, about the lumped centre of mass, pitch axis
  com_above_axle_m: 0.71        # l

driver_lumped:                  # paper, section V: the driver as one body in the controller design
  mass_kg: 67                   # M_D
  inertia_kgm2: 11.70           # J_D, about the driver's centre of mass, pitch axis
  # Height of the driver's centre of mass above the axle: the mass-weighted y of Table III's
  # segments (0.9708 m), read with its origin on the axle (see `geometry` below).
  com_above_axle_m: 0.971
  # Not in the paper: the rigid lump's inertias about its COM for roll (x) and yaw (y). The
  # parallel-axis sums of Table III's segments give 8.053 (roll), 1.037 (yaw) and 7.738 (pitch)
  # kg·m²; Table III's pitch sum is not the paper's J_D, so the roll and yaw sums are scaled by
  # J_D / 7.738 = 1.512: the lump keeps the body's shape and has the paper's pitch inertia.
  # (Unscaled, 8.053 + 1.037 < 11.70 would break the triangle inequality.)
  roll_inertia_kgm2: 12.18
  yaw_inertia_kgm2: 1.568

# Geometry the 3D model needs and the paper does not print.
#
# Reading of Table III: its y column puts the driver's whole-body COM at 0.971 m. If that y is
# measured from the wheel axle, the chassis (M - M_D = 22 kg) has its COM 0.085 m below the axle
# (67*0.971 + 22*y_c = 89*0.71) and a pitch inertia of only 0.02 kg·m² about it
# (J = J_D + 67*0.261² + J_c + 22*0.795²): a heavy, flat battery base, which is what Fig. 2 shows.
# Measured from the ground, the same balance would need a 22 kg chassis with an 18 kg·m² pitch
# inertia about a COM 0.8 m above the ground, which no such base has. So Table III's y origin is
# taken as the axle. Its x origin is not the axle (the driver's COM is at x = -0.104 m); the driver
# is placed so that the vehicle + driver COM is over the axle when upright, as a balancing vehicle
# settles.
geometry:
  track_width_m: 0.52           # wheel centre to centre; Segway-class transporters have 0.5-0.55 m,
                                # and the feet (z = +-80 mm in Table III) sit well inside
  platform:                     # the plate the driver stands on, part of the chassis base
    top_above_axle_m: 0.090     # foot COM at y = 124 mm (Table III) less ~35 mm foot-COM height
    length_m: 0.46              # along x; a foot is ~0.27 m long, with room to stand
    width_m: 0.38               # along z, between the wheels (track 0.52 m less tires and guards)
    thickness_m: 0.03
  base:                         # battery and motor box under the platform (drawing and COM check)
    length_m: 0.40
    height_m: 0.10
    width_m: 0.42
  handlebar:
    # Grips at the hand COMs of Table III (x = 230 mm, y = 1144 mm, z = +-192 mm), with x measured
    # from the driver's COM (x = -104 mm in Table III) since the driver stands over the axle.
    grip_forward_of_axle_m: 0.334
    grip_above_axle_m: 1.144
    grip_half_spacing_m: 0.192
    column_diameter_m: 0.04     # drawing only
    # Adjustable stem, as on commercial transporters (a telescoping handlebar column): the grip
    # height each driver is given lies in this range, chosen per subject and posture by the
    # posture file's `handlebar` rule (src/model/handlebar_stem.h). grip_above_axle_m above is the
    # nominal setting (the paper's, kept for the paper's posture whenever the driver reaches it
    # comfortably) and must lie in the range. The range (1.07-1.52 m above the ground with the
    # 0.22 m wheels) is not the paper's. The 1.45-2.05 m subjects need 0.89-1.12 m upright (elbows
    # at 25 deg) and 1.144 m in the paper's half-squat (tests/model/handlebar_stem_test.cpp checks
    # every such subject): the bottom leaves 4 cm below the shortest upright rider, the top stays
    # below a 2.05 m rider's standing elbow height (0.63 H, Drillis & Contini, + the platform:
    # 1.38 m above the axle) and leaves room for postures that bend the elbows more.
    stem: {min_grip_above_axle_m: 0.85, max_grip_above_axle_m: 1.30}
  imu_above_axle_m: 1.05        # MPU-6050 "on the handlebar" (paper, section II), just below the grips

sensors:
  # Counts per motor-shaft revolution of the encoders (after quadrature decoding). The paper does
  # not name the encoder; 0 means an ideal (unquantised) encoder. A typical incremental encoder
  # on such a motor has 1024 lines, i.e. 4096 counts per revolution.
  encoder_counts_per_rev: 0

# Tire model parameters (paper, Table II, eqs. 1-7). Several named sets; `default` picks one.
# Every set may also say `contact_parts: joined | separate` (default joined): where the wheel's
# overlap with a sharp-edged ground falls apart (standing on a level with a kerb's corner pressing
# in ahead), joined takes the parts as one overlap, a pneumatic tire's envelope; separate makes each
# part a contact of its own, as a rigid wheel's (src/ground/README.md, "enveloping tire").
tires:
  default: rubber
  sets:
    # Table II exactly as printed. Read literally, its transition speeds (mu_s reached only at 3 m/s
    # of slip) give a slip damping 2*mu_s*Fz*R²/v_mus of about 17 N·m·s/rad, far below the paper's
    # wheel-speed gain (409 N·m·s/rad): under that controller the wheels spin up. Kept for study.
    paper-table-II:
      vertical_stiffness_N_per_mm: 206      # k_z in F = k_z * d^theta with d in mm
      vertical_exponent: 1.1                # theta
      vertical_damping_Ns_per_mm: 2.06      # c_z
      lateral_stiffness_N_per_mm: 50        # k_y
      cornering_coefficient_N_per_deg: 50   # k_alpha
      mu_static: 0.95
      mu_dynamic: 0.75
      v_mu_static_mm_per_s: 3000
      v_mu_dynamic_mm_per_s: 6000
      rolling_resistance: 0.01              # f_v
      # Not in the paper. Below this speed of the wheel centre (slip angle) and of the rolling
      # surface (rolling resistance) the direction-dependent laws fade out smoothly instead of
      # switching sign: alpha = atan(v_y / sqrt(v_x² + v0²)), M_y ∝ w/sqrt(w² + v0²). 100 mm/s is
      # the static-friction speed of Adams' contact defaults (see rubber-adams), slow enough not
      # to change a rolling vehicle and soft enough (lateral damping k_alpha/v0 per tire) for an
      # explicit integrator.
      standstill_speed_mm_per_s: 100
      # Not in the paper. The rolling resistance's own standstill speed (default: the one above):
      # below it M_y is a viscous drag. A tyre's rolling resistance is hysteresis per distance
      # rolled and does not fade at a walking pace; faded over 100 mm/s it let an unpowered vehicle
      # roll on at 2-3 cm/s, which decided the 1 m/s dismount's drift after the drive cut for
      # 115-130 kg. From 10 to 20 mm/s that drift no longer moves (scenarios/homologation/README.md,
      # "The dismount's drift"); 20 mm/s keeps the viscous part's damping about the axle,
      # f_v·F_z·R²/v0, at 5 % of the slip damping, which the automatic step counts.
      rolling_standstill_speed_mm_per_s: 20
    # Table II with the transition speeds of Adams' own contact-friction defaults (100 and
    # 1000 mm/s), physically plausible for a rubber tire on pavement and 30 times stiffer in slip
    # than the printed set, so that the paper's controller keeps the wheels rolling.
    # See src/vehicle/README.md, "Tire slip and the paper's gains".
    rubber-adams:
      vertical_stiffness_N_per_mm: 206
      vertical_exponent: 1.1
      vertical_damping_Ns_per_mm: 2.06
      lateral_stiffness_N_per_mm: 50
      cornering_coefficient_N_per_deg: 50
      mu_static: 0.95
      mu_dynamic: 0.75
      v_mu_static_mm_per_s: 100
      v_mu_dynamic_mm_per_s: 1000
      rolling_resistance: 0.01
      standstill_speed_mm_per_s: 100
      rolling_standstill_speed_mm_per_s: 20   # as above
    # The default. A rubber tire reaches its friction peak at a longitudinal slip of roughly 5-15 %
    # (Pacejka, Tire and Vehicle Dynamics, ch. 1): 0.09-0.27 m/s of slip at this vehicle's 1.8 m/s.
    # 130 mm/s sits in that band and keeps two numerical and control margins (src/vehicle/README.md, "Tire slip and
    # the paper's gains"): the slip damping 2·1.5·mu_s·F_z·R²/v_mus ~ 520 N·m·s/rad stays 25 % above
    # the paper's wheel-speed gain (409), and the stiff wheel-slip mode lambda = b/J_wheel ~ 1860 1/s
    # lets a 3rd-order Runge-Kutta step of 1 ms (stable to h·lambda = 2.51) run with a 35 % margin
    # for load peaks. With Adams' 100 mm/s the same step sits at h·lambda = 2.4 and a yaw-in-place
    # slip oscillation grows.
    rubber:
      vertical_stiffness_N_per_mm: 206
      vertical_exponent: 1.1
      vertical_damping_Ns_per_mm: 2.06
      lateral_stiffness_N_per_mm: 50
      cornering_coefficient_N_per_deg: 50
      mu_static: 0.95
      mu_dynamic: 0.75
      v_mu_static_mm_per_s: 130
      v_mu_dynamic_mm_per_s: 1000
      rolling_resistance: 0.01
      standstill_speed_mm_per_s: 100
      rolling_standstill_speed_mm_per_s: 20   # as above
    # A brush tire with a contact-deflection state (model: brush; src/vehicle/tire_brush.h): the
    # paper's vertical spring and rolling resistance, F_x and F_y from the brush curve of the patch's
    # deflection (Pacejka, Tire and Vehicle Dynamics, 3rd ed., sections 3.2 and 7.1-7.2). At
    # standstill it is a spring (C/sigma), so a parked vehicle does not creep. Select it per
    # scenario with `vehicle: {tire_set: brush}`, and with the product controller tell it the slip
    # stiffness below (`controller: {product: {tyre_slip_stiffness_per_load: 15}}`; src/vehicle/README.md,
    # "Brush tire"). The loads below are the static ones of scenario A (70 kg rider): F_z ≈ 480 N per wheel.
    brush:
      model: brush
      vertical_stiffness_N_per_mm: 206      # Table II, as above
      vertical_exponent: 1.1
      vertical_damping_Ns_per_mm: 2.06
      mu_static: 0.95                       # Table II's mu_s; the brush slides at the same mu
      rolling_resistance: 0.01              # Table II
      standstill_speed_mm_per_s: 100        # as above (the brush has no slip angle: only the grade log reads it)
      rolling_standstill_speed_mm_per_s: 20 # as above
      # C_alpha/F_z. Measured on bicycle tires (the nearest published tires of this size and
      # load): 0.3 /deg normalised cornering stiffness on asphalt (VTI Rapport 952, "Measurements
      # of bicycle tyres friction characteristics as basis for simulation studies", Swedish National
      # Road and Transport Research Institute), which that report finds about 50 % above the
      # earlier published bicycle-tire measurements (so ≈ 0.2 /deg; e.g. Dressel & Rahman, Vehicle
      # System Dynamics 50, 2012). 0.25 /deg = 14.3 /rad, between them.
      cornering_stiffness_per_load_per_rad: 14.3
      # C_kappa/F_z. No measurement of a small-wheel tire's longitudinal slip stiffness was found.
      # In the brush model both stiffnesses come from the same tread elements over the same contact
      # (C_kappa = 2·c_px·a², C_alpha = 2·c_py·a², Pacejka section 3.2.2), so the tread alone gives
      # C_kappa ≈ C_alpha; measured road tires have C_kappa at or above C_alpha, because the carcass'
      # lateral compliance lowers C_alpha. Taken as 15 (≈ C_alpha/F_z). Scenario A's peak wheel
      # torque depends on it under the paper's gains: 99.7 N·m, 186.6 halved, 83.8 doubled, against
      # 70.8 N·m for a rigid tire (tests/sim/brush_tire_test.cpp; src/vehicle/README.md, "Brush tire"): rolling at V
      # the tire resists slip with C_kappa/V, which at 1.8 m/s is barely above the controller's positive
      # wheel-speed gain, so no choice of this tire's other parameters removes it. Under the product
      # controller as shipped, told this value (controller.product.tyre_slip_stiffness_per_load: 15),
      # it does not: 40.2 N·m, 41.8 halved, 39.3 doubled, against 39.4 for a rigid tire on the same
      # S-curve (without the controller's tyre model 42.4, 44.9 halved: +14 %).
      slip_stiffness_per_load: 15
      # sigma_alpha = C_alpha / C_Fy (Pacejka section 7.2: the cornering stiffness over the tire's
      # lateral stiffness) with Table II's k_y = 50 N/mm: 14.3 · 480 N / 50 N/mm = 137 mm, inside
      # the 100-300 mm measured on bicycle tires (VTI Rapport 952: 200-300 mm; it cites one earlier
      # study at a factor 2-3 less). Scenario A drives straight and does not depend on it.
      lateral_relaxation_length_mm: 140
      # sigma_kappa: between the tread's alone, the contact half-length a = sqrt(2·R·d) = 31 mm at
      # this load (R = 0.22 m, Table II's spring deflected 2.2 mm; Pacejka section 7.1: a rigid
      # carcass relaxes over about a), and sigma_alpha (the longitudinal carcass is the stiffer,
      # so sigma_kappa < sigma_alpha). 70 mm; halved (35 mm ≈ a) or doubled (140 mm ≈ sigma_alpha)
      # scenario A's peak wheel torque moves by +11.5 % / -6.7 % under the paper's gains, +0.2 % /
      # -0.5 % under the product controller told C_kappa (tests/sim/brush_tire_test.cpp).
      longitudinal_relaxation_length_mm: 70
      # c/F_z: the patch's damping in parallel with its spring, the only damping a standing wheel
      # has against spinning on it. Not measured: set equal to the default set's slip damping at
      # zero slip, 1.5·mu_s/v_mus = 1.5 · 0.95 / 0.13 m/s = 11.0 s/m per newton of load, so that
      # the spin mode keeps the same margin over the controller's positive wheel-speed feedback
      # (src/vehicle/README.md, "Tire slip and the paper's gains": 2·c·R² ≈ 520 > 409 N·m·s/rad).
      contact_damping_per_load_s_per_m: 11

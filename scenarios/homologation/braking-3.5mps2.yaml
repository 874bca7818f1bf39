# eKFV type-approval track (Elektrokleinstfahrzeuge-Verordnung, Annex, section 2.4): braking
# at 3.5 m/s² or more, staying balanced. On level ground the set-point ramps at 1 m/s² to 2.8 m/s
# (10 km/h, the top of the annex's 8 ± 2 km/h), holds it 1 s, then falls to rest at 3.5 m/s² (0.8 s).
# With the product controller (src/control/README.md, "The product controller"), a 70 kg rider standing upright.
# Checks (summary.json `homologation`, sim/homologation_monitor.h): no fall, no pitch-limit shutdown,
# no wheel spinning while braking (slip below 0.5 m/s), the vehicle at rest at the end. Not the
# deceleration: the product controller paces the stop as the inverted pendulum allows, and the
# vehicle brakes at a mean fully developed deceleration of 1.10 m/s², not 3.5, which this upright
# rider cannot hold (25.6° of chassis pitch; scenarios/homologation/README.md).
name: braking-3.5mps2
description: Braking at 3.5 m/s² from 2.8 m/s to rest, product controller
duration_s: 8

subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver:
  model: segmented
  active_balance: {hips: true}       # legs that sway sideways over the wheels (src/driver/README.md, "Frontal-plane hips")
  motion: ../../motions/still.yaml
  posture: ../../bodies/driver-posture-upright.yaml
vehicle:
  file: ../../bodies/vehicle.yaml

setpoint:
  speed:
    - hold: {duration_s: 0.5}
    - ramp: {to_m_per_s: 2.8, rate_m_per_s2: 1.0}
    - hold: {duration_s: 1}
    - ramp: {to_m_per_s: 0, rate_m_per_s2: 3.5}

controller:
  mode: product
  gains: design
  poles: "-5±1.02i,-10±2.03i"

safety:
  enabled: true

homologation: {}                     # judged by the default limits (scenarios/homologation/README.md, "The type-approval track")

outputs:
  rate_Hz: 200

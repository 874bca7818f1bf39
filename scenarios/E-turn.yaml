# A turn at speed: the vehicle cruises at 1.5 m/s and a yaw-rate command of 30 °/s, ramped in and
# out, turns it through a differential wheel torque (the paper stresses the coupling of longitudinal
# motion and turn in its 3D model).
name: E-turn
description: Turn at 1.5 m/s with a 30 °/s yaw-rate command
duration_s: 12

subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver:
  model: segmented
  motion: ../motions/still.yaml
vehicle:
  file: ../bodies/vehicle.yaml

setpoint:
  speed:
    - hold: {duration_s: 0.5}
    - ramp: {to_m_per_s: 1.5, rate_m_per_s2: 1.0}
  yaw_rate:
    - hold: {duration_s: 4}
    - ramp: {to_deg_per_s: 30, rate_deg_per_s2: 30}
    - hold: {duration_s: 4}
    - ramp: {to_deg_per_s: 0, rate_deg_per_s2: 30}

controller:
  gains: design
  poles: "-5±1.02i,-10±2.03i"
  yaw_gain_Nm_per_rad_per_s: 120     # differential wheel torque per yaw-rate error (1.3 % steady error)

outputs:
  rate_Hz: 200
  snapshots: {times_s: [2.0, 7.0], views: [top, three-quarter]}

# Paper section VI.B (category B): externally assigned set-point, moving driver. The driver bends
# knees, hips and elbows rhythmically (Fig. 11) while the vehicle cruises at 1.8 m/s; the movement
# shows in the driver's COM (Fig. 12), the force on the platform (Fig. 13) and the wheel torques
# (Fig. 14), while the vehicle stays balanced.
name: B-setpoint-moving-driver
description: 1.8 m/s set-point with a rhythmic knee bend (paper Figs. 11-14)
duration_s: 12

subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver:
  model: segmented
  motion: ../motions/knee-bend.yaml
vehicle:
  file: ../bodies/vehicle.yaml

setpoint:
  speed:
    - hold: {duration_s: 0.5}
    - ramp: {to_m_per_s: 1.8, rate_m_per_s2: 1.0}

controller:
  gains: design
  poles: "-5±1.02i,-10±2.03i"

safety:
  enabled: true
  force_rise_threshold_N: 150

outputs:
  rate_Hz: 200
  snapshots: {times_s: [1.0, 4.5, 5.5], views: [side]}

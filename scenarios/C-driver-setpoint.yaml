# Paper section VI.C (category C): the set-point is assigned by the driver. The commanded
# acceleration follows the chassis pitch (beyond a dead band), so leaning forward speeds the vehicle
# up and leaning back slows it down (Figs. 15-17). The driver leans forward, stands, then leans back.
#
# The gain is negative, and must be: once the balance controller has caught a driver who leans
# forward, the whole vehicle + driver COM is back over the axle, which the chassis achieves by
# pitching *back* (theta_ss = a/g - (m_D/M)·delta/l for a COM shift delta). Commanding a = -k·theta
# then accelerates the leaning driver and is a negative feedback, stable for any k. A positive gain
# closes a positive loop through the acceleration lean a/g and runs away once k > g per radian
# (0.17 m/s² per degree).
name: C-driver-setpoint
description: Driver-assigned set-point from the chassis pitch, lean forward then back (paper Figs. 15-17)
duration_s: 16

subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver:
  model: segmented
  motion: ../motions/lean-forward-then-back.yaml
vehicle:
  file: ../bodies/vehicle.yaml

setpoint:
  driver_lean:
    gain_m_per_s2_per_deg: -0.25     # commanded acceleration per degree of pitch beyond the dead band
    dead_band_deg: 0.3               # above the ~0.2° the chassis holds against rolling resistance
    max_speed_m_per_s: 3.0
    max_reverse_speed_m_per_s: 0.5
    max_acceleration_m_per_s2: 1.0

controller:
  gains: design
  poles: "-5±1.02i,-10±2.03i"

safety:
  enabled: true
  force_rise_threshold_N: 150

outputs:
  rate_Hz: 200
  snapshots: {times_s: [1.0, 5.0, 12.0], views: [side]}

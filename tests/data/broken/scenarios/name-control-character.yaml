# expect: status=2 key=name message=holds a control character
name: "a\tb"
# Paper section VI.A (category A): externally assigned set-point, driver standing still and rigid.
# The vehicle accelerates at 1 m/s² from t = 1 s to a steady 1.8 m/s (Figs. 9-10). A plain step to
# 1.8 m/s would make the vehicle fall with the paper's gains (pitch passes 48° even in the ideal
# planar model), so the set-point is ramped, as a rider would.
description: 1.8 m/s set-point reached by a 1 m/s² ramp, rigid driver (paper Figs. 9-10)
duration_s: 10

subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver:
  model: rigid                       # the driver's segments welded together onto the chassis
vehicle:
  file: ../../../../bodies/vehicle.yaml       # tire set: the file's default (rubber-adams)

setpoint:
  speed:
    - hold: {duration_s: 1}
    - ramp: {to_m_per_s: 1.8, rate_m_per_s2: 1.0}

controller:
  rate_Hz: 1000
  gains: design                      # pole placement on this driver + vehicle at start-up
  poles: "-5±1.02i,-10±2.03i"        # the paper's poles

safety:
  enabled: true
  force_rise_threshold_N: 150

outputs:
  rate_Hz: 200
  snapshots: {times_s: [0.5, 2.0, 6.0], views: [side, three-quarter]}

# expect: status=2 key=disturbances[0].gust.hold_s message=missing
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: segmented, motion: ../../../../motions/still.yaml}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
disturbances:
  - gust: {force_N: 30, start_s: 0.5, rise_s: 0.3, fall_s: 0.3, direction: left}

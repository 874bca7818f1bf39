# expect: status=2 key=disturbances[0].push.start_s message=expected a number in [0, 2], found 5000
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: segmented, motion: ../../../../motions/still.yaml}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
disturbances:
  - push: {force_N: 100, duration_s: 0.2, start_s: 5000}

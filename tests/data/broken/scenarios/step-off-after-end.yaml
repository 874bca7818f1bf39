# expect: status=2 key=driver.step_off.time_s message=not before the run ends
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver:
  model: segmented
  motion: ../../../../motions/still.yaml
  step_off: {time_s: 1.8, second_foot_after_s: 0.3}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}

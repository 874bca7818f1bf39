# expect: status=2 key=driver.step_off message=cannot step off
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver:
  model: rigid
  step_off: {time_s: 0.5}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}

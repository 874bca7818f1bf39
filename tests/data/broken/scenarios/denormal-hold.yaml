# expect: status=2 key=setpoint.speed[1].hold.duration_s message=expected a number in [0.001, 3600], found 5e-324
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
    - hold: {duration_s: 5e-324}

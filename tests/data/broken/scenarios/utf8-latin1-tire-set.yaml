# expect: status=2 key=vehicle.tire_set message=not valid UTF-8
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml, tire_set: "rübber"}
setpoint:
  speed:
    - hold: {duration_s: 1}

# expect: status=2 key=controller.poles message=outside the range a design accepts
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
controller: {poles: "-1e-310,-2,-3,-4"}

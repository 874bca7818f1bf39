# expect: status=2 key=controller.gains[0] message=expected a number in [-1e+06, 1e+06], found 1e300
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
controller: {gains: [1e300, -709, -2215, -409]}

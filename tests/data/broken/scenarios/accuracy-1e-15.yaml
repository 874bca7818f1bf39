# expect: status=2 key=simulation.accuracy message=expected a number in [1e-10, 0.1]
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
simulation: {accuracy: 1e-15}

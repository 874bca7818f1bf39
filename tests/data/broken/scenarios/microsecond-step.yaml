# expect: status=2 key=simulation.step_s message=expected a number in [1e-05, 0.01], found 1e-6
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
simulation: {integrator: rk3, step_s: 1e-6}

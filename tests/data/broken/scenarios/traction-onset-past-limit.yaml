# expect: status=2 key=controller.product.slip_onset_ratio message=expected less than slip_limit_ratio
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
controller: {mode: product, product: {slip_onset_ratio: 0.2, slip_limit_ratio: 0.1}}
setpoint:
  speed:
    - hold: {duration_s: 1}

# expect: status=2 key=controller.product.drive_cut_drift_m_per_s message=expected a number in [0, 1]
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
controller: {mode: product, product: {drive_cut_drift_m_per_s: -0.01}}

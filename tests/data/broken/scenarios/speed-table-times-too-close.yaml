# expect: status=2 key=setpoint.speed[1].table.time_s message=times must increase by at least 0.001 s
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
    - table: {time_s: [0, 1e-9, 1], speed_m_per_s: [0, 0.5, 1]}

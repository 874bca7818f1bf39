# expect: status=2 key=setpoint.speed[0].table.time_s message=times must increase
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - table: {time_s: [0, 2, 1], speed_m_per_s: [0, 1, 1.5]}

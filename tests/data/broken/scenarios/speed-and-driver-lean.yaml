# expect: status=2 key=setpoint message=give exactly one of 'speed'
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  driver_lean: {gain_m_per_s2_per_deg: 0.1, dead_band_deg: 1, max_speed_m_per_s: 2, max_acceleration_m_per_s2: 1}
  speed:
    - hold: {duration_s: 1}
    - ramp: {to_m_per_s: 1.0, rate_m_per_s2: 1.0}

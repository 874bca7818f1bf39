# expect: status=2 key=outputs.video.fps message=more than outputs.rate_Hz = 50
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
outputs: {rate_Hz: 50, video: {fps: 60}}

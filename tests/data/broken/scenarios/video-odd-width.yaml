# expect: status=2 key=outputs.video.width_px message=expected an even number of pixels
name: broken
duration_s: 2
subject: {height_m: 1.75, mass_kg: 70, sex: male, table: winter}
driver: {model: rigid}
vehicle: {file: ../../../../bodies/vehicle.yaml}
setpoint:
  speed:
    - hold: {duration_s: 1}
outputs: {video: {fps: 25, width_px: 641}}

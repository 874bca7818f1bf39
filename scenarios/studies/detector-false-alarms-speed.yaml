# False alarms of the panic detectors in normal riding, an upright rider through the speed range to 3 m/s and hard braking at 2 m/s², with IMU noise (0.1° pitch, 0.5 °/s rate, two noise seeds), for the
# population of the detection study (10 women and 10 men from NHANES 2015-2018, seed 2026). Every
# detector only records (safety.enabled false): each run gives every detector's peak statistic, so a
# detector with threshold x fires in a run exactly when x <= that peak, for every x at once (scenarios/studies/README.md,
# "Which panic detector?").
#
#   ridersim sweep scenarios/studies/detector-false-alarms-speed.yaml --jobs 1
name: detector-false-alarms-speed
description: "False alarms in normal riding, an upright rider through the speed range to 3 m/s and hard braking at 2 m/s², with IMU noise (0.1° pitch, 0.5 °/s rate, two noise seeds)"
scenario: ../normal-riding-speed-range.yaml
set:
  duration_s: 6.5
  safety.enabled: false
  outputs.plots: false
  outputs.snapshots.times_s: []
  controller.sensors.imu_pitch_noise_deg: 0.1
  controller.sensors.imu_rate_noise_deg_per_s: 0.5
population:
  model: ../../bodies/population/us-adults-nhanes.yaml
  sexes: [female, male]
  count_per_sex: 10
  seed: 2026
repetitions: {count: 2, seed_key: controller.sensors.seed}

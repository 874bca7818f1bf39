# expect: status=2 key=grid message=more than the 100000 one study may have
# command: sweep {file} --out {out}
# Three axes of 1000 values each, each within the per-axis cap: 10^9 runs, refused from the counts
# before any run is planned (it died of memory after 11 s before).
name: broken-study
scenario: ../../../../scenarios/A-setpoint-still-driver.yaml
grid:
  keys:
    subject.mass_kg: {from: 40, to: 139.9, step: 0.1}
    subject.height_m: {from: 1.5, to: 1.9995, step: 0.0005}
    controller.sensors.seed: {from: 1, to: 1000, step: 1}

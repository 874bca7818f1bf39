# expect: status=2 key=scenario message=is a device
# command: sweep {file} --out {out}
name: broken-study
scenario: /dev/zero
set:
  duration_s: 1.0
grid:
  keys:
    subject.mass_kg: [60, 75]

# expect: status=2 in=--set key=safety.tilt_back.max_tilt_deg message=would drive the vehicle into its own shutdown
# command: run {data}/scenarios/tilt-back-speed-limit.yaml --set safety.tilt_back.max_tilt_deg=12 --set safety.pitch_shutdown.backward_deg=5 --out {out}
# Each value is within its own range; together the tilt-back reaches the shutdown.

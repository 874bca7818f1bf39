# expect: status=2 in=--set key=na\x1Bcme message=unknown key
# command: run {data}/scenarios/A-setpoint-still-driver.yaml --set "$(printf 'na\033cme=1')" --out {out}
# A key holding ESC (ESC c resets a terminal) is echoed escaped, never raw.

#!/usr/bin/env python3
"""The panic detectors' trade-off from the detector studies' sweep.csv files.

    scenarios/studies/detector_tradeoff.py OUT_DIR [--crouch-start 3.0]

OUT_DIR holds the study folders `ridersim sweep` wrote (detector-detection/, detector-false-alarms-*/).
Every run recorded every detector's peak statistic with no detector acting, and a detector with
threshold x fires in a run exactly when x <= that peak (README, "Which panic detector?"). So for each
threshold x: false-alarm rate = share of normal-riding runs with peak >= x, detection rate = share of
crouch runs with peak >= x. Writes OUT_DIR/detector-tradeoff/{<detector>.dat, tradeoff.png, table.md}
and prints the table. The delay is the would-fire time of each run's configured threshold minus the
crouch's start.
"""
import csv
import glob
import math
import os
import subprocess
import sys

DETECTORS = [  # name, peak column, unit, label
    ("absolute", "absolute_peak_N", "N", "absolute rise [N]"),
    ("relative", "relative_peak_share_of_standing", "", "rise / standing force"),
    ("rate", "rate_peak_N_per_s", "N/s", "dF/dt held 30 ms [N/s]"),
]


def rows(path, statuses=("complete",)):
    with open(path) as f:
        return [r for r in csv.DictReader(f) if r["status"] in statuses]


def num(r, key):
    v = r.get(key, "")
    return float(v) if v not in ("", None) else None


def rate(values, x):
    return sum(1 for v in values if v is not None and v >= x) / len(values) if values else float("nan")


def main():
    out = sys.argv[1]
    start = float(sys.argv[sys.argv.index("--crouch-start") + 1]) if "--crouch-start" in sys.argv else 3.0
    # A crouch run that fell (the fastest crouch, with no detector acting) still recorded its peaks.
    crouch = rows(os.path.join(out, "detector-detection", "sweep.csv"), ("complete", "fell"))
    fell = sum(1 for r in crouch if r["status"] == "fell")
    lightPath = os.path.join(out, "detector-detection-light", "sweep.csv")
    lightRuns = rows(lightPath, ("complete", "fell")) if os.path.exists(lightPath) else []
    normal = {}
    for path in sorted(glob.glob(os.path.join(out, "detector-false-alarms-*", "sweep.csv"))):
        normal[os.path.basename(os.path.dirname(path)).replace("detector-false-alarms-", "")] = rows(path)
    # Hard braking at 2 m/s² from 3 m/s (the "speed" study) takes the vehicle to its limits (chassis
    # at 20-25°, motors saturating): reported on its own, not pooled into normal riding.
    hard = normal.pop("speed", [])
    allNormal = [r for rs in normal.values() for r in rs]
    dest = os.path.join(out, "detector-tradeoff")
    os.makedirs(dest, exist_ok=True)
    lines = []
    say = lambda s="": (print(s), lines.append(s))
    say(f"{len(crouch)} crouch runs ({fell} fell after the crouch, no detector acting); normal riding: " + ", ".join(f"{k} {len(v)}" for k, v in normal.items()))
    say()
    say("| detector | false alarms (normal riding) | fired before the crouch | misses (crouch) | misses below 55 kg | "
        "delay from crouch start [s] | largest normal-riding peak | smallest crouch peak | recommended | "
        "false alarms / misses at recommended |")
    say("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    plots = []
    for name, col, unit, label in DETECTORS:
        fa = [num(r, col) for r in allNormal]
        det = [num(r, col) for r in crouch]
        fire = f"{name}_would_fire_time_s"
        # The configured threshold is not in the row: recover it from the runs that fired (none: "?").
        falseAlarms = sum(1 for r in allNormal if num(r, fire) is not None)
        # In a crouch run, a trip before the crouch starts is a false alarm, not a detection.
        early = sum(1 for r in crouch if num(r, fire) is not None and num(r, fire) < start)
        misses = sum(1 for r in crouch if num(r, fire) is None)
        light = [r for r in crouch + lightRuns if (num(r, "driver_mass_kg") or 1e9) < 55]
        lightMisses = sum(1 for r in light if num(r, fire) is None)
        delays = [num(r, fire) - start for r in crouch if num(r, fire) is not None and num(r, fire) >= start]
        worstNormal = max(v for v in fa if v is not None)
        weakestCrouch = min(v for v in det if v is not None)
        # Recommended: 10 % above the largest statistic any normal ride produced (no false alarm with a
        # margin for riders and riding not in the study), unless that misses more than it must.
        recommended = 1.1 * worstNormal
        recFa, recMiss = rate(fa, recommended), 1 - rate(det, recommended)
        delay = f"{min(delays):.3f}-{max(delays):.3f}" if delays else "-"
        say(f"| {name} | {falseAlarms}/{len(allNormal)} | {early}/{len(crouch)} | {misses}/{len(crouch)} | "
            f"{lightMisses}/{len(light)} | {delay} | {worstNormal:.4g} {unit} | {weakestCrouch:.4g} {unit} | "
            f"{recommended:.4g} {unit} | {recFa:.1%} / {recMiss:.1%} |")
        # The curve: detection rate against false-alarm rate as the threshold sweeps over every peak.
        xs = sorted(set(v for v in fa + det if v is not None))
        with open(os.path.join(dest, f"{name}.dat"), "w") as f:
            f.write(f"# threshold[{unit or '1'}] false_alarm_rate detection_rate\n")
            for x in [xs[0] * 0.5] + xs + [xs[-1] * 1.01]:
                f.write(f"{x:.6g} {rate(fa, x):.6f} {rate(det, x):.6f}\n")
        plots.append(f"'{dest}/{name}.dat' using 2:3 with steps lw 2 title '{name}'")
    say()
    say("Misses per crouch (configured thresholds):")
    for motion in sorted(set(r["driver.motion"] for r in crouch)):
        rs = [r for r in crouch if r["driver.motion"] == motion]
        say(f"- {os.path.basename(motion)}: " + ", ".join(
            f"{n} {sum(1 for r in rs if num(r, n + '_would_fire_time_s') is None)}/{len(rs)}" for n, _, _, _ in DETECTORS))
    say()
    if hard:
        say("Speed range to 3 m/s and hard braking at 2 m/s² (not pooled): " + ", ".join(
            f"{n} fires in {sum(1 for r in hard if num(r, n + '_would_fire_time_s') is not None)}/{len(hard)}"
            f" (at {min(num(r, n + '_would_fire_time_s') for r in hard if num(r, n + '_would_fire_time_s') is not None):.2f}"
            f"-{max(num(r, n + '_would_fire_time_s') for r in hard if num(r, n + '_would_fire_time_s') is not None):.2f} s)"
            for n, _, _, _ in DETECTORS) + f"; max |pitch| {min(num(r, 'max_abs_pitch_deg') for r in hard):.1f}-"
            f"{max(num(r, 'max_abs_pitch_deg') for r in hard):.1f}°")
        say()
    say("Largest statistic per normal-riding study:")
    for study, rs in normal.items():
        say(f"- {study}: " + ", ".join(
            f"{n} peak max {max(num(r, c) for r in rs):.4g}" for n, c, _, _ in DETECTORS))
    with open(os.path.join(dest, "table.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    gp = (f"set terminal pngcairo size 900,600; set output '{dest}/tradeoff.png';"
          "set xlabel 'false-alarm rate (normal riding)'; set ylabel 'detection rate (panic crouch)';"
          "set xrange [-0.02:1.02]; set yrange [-0.02:1.02]; set key bottom right; set grid;"
          "set title 'Panic detectors: detection against false alarms as the threshold varies';"
          "plot " + ", ".join(plots))
    subprocess.run(["gnuplot", "-e", gp], check=False)


if __name__ == "__main__":
    main()

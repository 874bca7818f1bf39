#!/usr/bin/python3
"""report.html in a real browser: a short shipped scenario whose safety detector fires is run, and its
report is opened in headless chromium (tests/browser/headless.py). The test fails if the page has a
script error, a console error or a failed load; if the verdict card is not the first thing on the page;
if the 3D replay does not draw, or draws the same picture at two times; or if report.html copied alone
into an empty folder does not show every image (and the film's poster).

    report_browser_test.py --ridersim build/release/src/cli/ridersim --scenarios scenarios --out DIR

Exit status 0 on success, 1 on a failed check (each printed), 77 when chromium is missing (ctest: skipped).
"""

import argparse
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import headless  # noqa: E402

# D shortened (5 s, the crouch at 3 s) with the detector acting, so that the verdict, the events, the
# braking limit lines and the replay all have something to show; plots, two snapshots and a small film.
SCENARIO = "D-short-panic-crouch.yaml"
OVERRIDES = (
    "safety.enabled=true",
    "outputs.plots=true",
    "outputs.snapshots.times_s=[1, 4]",
    "outputs.video.fps=10",
    "outputs.video.width_px=320",
    "outputs.video.height_px=180",
)
REPLAY_TIMES = (1.0, 4.0)  # [s]: before the crouch, and braking after the trigger


def run_scenario(ridersim, scenarios, out):
    command = [ridersim, "run", os.path.join(scenarios, SCENARIO), "--out", out]
    for o in OVERRIDES:
        command += ["--set", o]
    started = time.monotonic()
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    print(f"ridersim run: exit {done.returncode} in {time.monotonic() - started:.1f} s", flush=True)
    if done.returncode != 0:
        print(done.stdout, done.stderr, sep="\n")
        raise SystemExit(1)


def check_report(page, checks):
    for problem in page.problems():
        checks.check(False, "the page reports no problem: " + problem)
    checks.check(not page.problems(), "no script error, console error or failed load")
    first = page.evaluate("(() => { const s = document.querySelector('body > section'); "
                          "return s ? [s.id, Math.round(s.getBoundingClientRect().top)] : null; })()")
    checks.check(first is not None and first[0] == "verdict" and first[1] < 200,
                 f"the verdict card is the first section, at the top of the page (got {first})")
    verdict = page.evaluate("document.getElementById('verdict').textContent")
    checks.check("TRIGGERED" in verdict, "the verdict says the detector TRIGGERED")
    figures = page.evaluate("document.querySelectorAll('#key-figures tr').length")
    checks.check(figures >= 5, f"the key figures follow the verdict ({figures} rows)")

    error = page.evaluate("window.ridersimReplay ? window.ridersimReplay.error : 'no window.ridersimReplay'")
    if not checks.check(error is None, f"the 3D replay runs (error: {error})"):
        return
    stats = []
    for t in REPLAY_TIMES:
        shown = page.evaluate(f"window.ridersimReplay.seek({t})")
        stats.append(page.evaluate("window.ridersimReplay.pixelStats()"))
        print(f"      replay at {t} s (frame time {shown} s): {stats[-1]}", flush=True)
    for t, s in zip(REPLAY_TIMES, stats):
        checks.check(s["width"] > 100 and s["nonBackground"] > 0.05,
                     f"the replay's canvas is drawn at {t} s ({100 * s['nonBackground']:.0f} % not background)")
    checks.check(stats[0]["hash"] != stats[1]["hash"], "the replay draws different pictures at the two times")
    cursor = page.evaluate("document.querySelectorAll('#replay canvas.replay-plot').length")
    checks.check(cursor >= 3, f"the replay's plots are drawn ({cursor})")
    marks = page.evaluate("document.querySelectorAll('#replay .replay-event').length")
    checks.check(marks >= 1, f"the events are on the replay's time line ({marks})")


def check_images(page, checks, where):
    headless.check_images_embedded(page, checks, where, at_least=3)
    film = page.evaluate("(() => { const v = document.querySelector('video'); "
                         "return v ? [v.poster.slice(0, 21), v.src.slice(0, 21)] : null; })()")
    checks.check(film is not None and film[0] == "data:image/png;base64" and film[1] == "data:video/mp4;base64",
                 f"{where}: the film and its poster are embedded ({film})")
    poster = page.evaluate("new Promise(r => { const i = new Image(); i.onload = () => r(i.naturalWidth); "
                           "i.onerror = () => r(0); i.src = document.querySelector('video').poster; })")
    checks.check(poster > 0, f"{where}: the poster decodes ({poster} px wide)")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ridersim", required=True)
    parser.add_argument("--scenarios", required=True, help="the shipped scenarios folder")
    parser.add_argument("--out", required=True, help="a folder for the run, the copy and the screenshots")
    args = parser.parse_args()
    if not headless.find_chromium():
        print("chromium is not installed (Debian: apt install chromium): skipped")
        return 77
    started = time.monotonic()
    shutil.rmtree(args.out, ignore_errors=True)
    os.makedirs(args.out)
    run = os.path.join(args.out, "run")
    run_scenario(args.ridersim, args.scenarios, run)
    alone = os.path.join(args.out, "alone")
    os.makedirs(alone)
    shutil.copy(os.path.join(run, "report.html"), alone)
    checks = headless.Checks()
    with headless.Browser() as browser:
        page = browser.open(os.path.join(run, "report.html"))
        check_report(page, checks)
        size = page.screenshot(os.path.join(args.out, "report.png"))
        checks.check(size > 50_000, f"a screenshot of the page is taken ({size} bytes: report.png)")
        page = browser.open(os.path.join(alone, "report.html"))
        checks.check(not page.problems(), "report.html alone: no error, no failed load " + "; ".join(page.problems()))
        check_images(page, checks, "report.html alone")
    print(f"browser test: {len(checks.failures)} failed, {time.monotonic() - started:.1f} s", flush=True)
    return 1 if checks.failures else 0


if __name__ == "__main__":
    sys.exit(main())

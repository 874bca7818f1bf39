#!/usr/bin/python3
"""A study's report.html in a real browser: a two-rider crouch study (a 40 kg rider whose crouch the
150 N detector misses, a 90 kg one it catches) is run, and its report is opened in headless chromium
(tests/browser/headless.py). The test fails if the page has a script error, a console error or a failed
load; if the outcome counts are not at the top or do not read 1 triggered and 1 missed; if the runs
table does not have a row per run with its command, or does not sort when its header is clicked; if
an image is missing or blank; or if report.html copied alone into an empty folder loses an image.

    study_browser_test.py --ridersim build/release/src/cli/ridersim --scenarios scenarios --out DIR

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

STUDY = """name: crouch
scenario: {scenario}
expect_trigger: true
set:
  duration_s: 4
  safety.enabled: true
  safety.detectors: [absolute]
grid:
  keys:
    subject.mass_kg: [40, 90]
"""

# The share of an image's pixels that differ from its corner pixel (the background), drawn on a canvas.
INK = """Array.from(document.querySelectorAll('#plots img, #detector-curves img')).map(img => {
  const c = document.createElement('canvas'); c.width = img.naturalWidth; c.height = img.naturalHeight;
  if (!c.width || !c.height) return 0;
  const g = c.getContext('2d'); g.drawImage(img, 0, 0);
  const d = g.getImageData(0, 0, c.width, c.height).data; let ink = 0;
  for (let i = 0; i < d.length; i += 4)
    if (Math.abs(d[i] - d[0]) + Math.abs(d[i + 1] - d[1]) + Math.abs(d[i + 2] - d[2]) > 30) ++ink;
  return ink / (d.length / 4); })"""


def run_study(ridersim, scenarios, out):
    study = os.path.join(out, "crouch.yaml")
    with open(study, "w") as f:
        f.write(STUDY.format(scenario=os.path.join(os.path.abspath(scenarios), "D-short-panic-crouch.yaml")))
    started = time.monotonic()
    done = subprocess.run([ridersim, "sweep", study, "--out", os.path.join(out, "study"), "--jobs", "2"],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    print(f"ridersim sweep: exit {done.returncode} in {time.monotonic() - started:.1f} s\n{done.stdout}", flush=True)
    if done.returncode != 0:
        print(done.stderr)
        raise SystemExit(1)
    return done.stdout


def check_page(page, checks):
    for problem in page.problems():
        checks.check(False, "the page reports no problem: " + problem)
    checks.check(not page.problems(), "no script error, console error or failed load")
    top = page.evaluate("(() => { const e = document.getElementById('outcome-counts'); "
                        "return e ? Math.round(e.getBoundingClientRect().top) : null; })()")
    checks.check(top is not None and top < 300, f"the outcome counts are at the top of the page (at {top} px)")
    counts = page.evaluate("['triggered', 'missed', 'fell'].map(o => { const e = document.getElementById('count-' + o); "
                           "return e ? parseInt(e.textContent, 10) : null; })")
    checks.check(counts == [1, 1, 0], f"the counts read 1 triggered, 1 missed, 0 fell (got {counts})")
    rows = page.evaluate("Array.from(document.querySelectorAll('#runs tbody tr')).map(r => r.dataset.command || '')")
    checks.check(len(rows) == 2 and all("ridersim run" in c for c in rows),
                 f"the runs table has a row per run, each with its command ({len(rows)} rows)")
    # Sorting: click the mass column's header twice; the first row's mass must go from one end to the other.
    order = page.evaluate("""(() => {
      const table = document.getElementById('runs');
      const heads = Array.from(table.querySelectorAll('thead th'));
      const k = heads.findIndex(h => h.textContent.includes('mass'));
      if (k < 0) return null;
      const first = () => table.querySelector('tbody tr').children[k].textContent.trim();
      heads[k].click(); const a = first(); heads[k].click(); const b = first();
      return [a, b]; })()""")
    checks.check(order is not None and order[0] != order[1],
                 f"clicking the mass header sorts the runs one way, then the other ({order})")


def check_images(page, checks, where):
    headless.check_images_embedded(page, checks, where, at_least=2)
    ink = page.evaluate(INK)
    checks.check(len(ink) >= 1 and min(ink) > 0.005,
                 f"{where}: no plot is blank (least ink {100 * min(ink or [0]):.2f} % of its pixels)")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ridersim", required=True)
    parser.add_argument("--scenarios", required=True, help="the shipped scenarios folder")
    parser.add_argument("--out", required=True, help="a folder for the study, the copy and the screenshot")
    args = parser.parse_args()
    if not headless.find_chromium():
        print("chromium is not installed (Debian: apt install chromium): skipped")
        return 77
    started = time.monotonic()
    shutil.rmtree(args.out, ignore_errors=True)
    os.makedirs(args.out)
    terminal = run_study(args.ridersim, args.scenarios, args.out)
    checks = headless.Checks()
    checks.check("1 triggered, 1 missed" in terminal, "the terminal's last lines count 1 triggered, 1 missed")
    report = os.path.join(args.out, "study", "report.html")
    alone = os.path.join(args.out, "alone")
    os.makedirs(alone)
    shutil.copy(report, alone)
    with headless.Browser() as browser:
        page = browser.open(report)
        check_page(page, checks)
        check_images(page, checks, "report.html")
        size = page.screenshot(os.path.join(args.out, "study.png"))
        checks.check(size > 20_000, f"a screenshot of the page is taken ({size} bytes: study.png)")
        page = browser.open(os.path.join(alone, "report.html"))
        checks.check(not page.problems(), "report.html alone: no error, no failed load " + "; ".join(page.problems()))
        check_images(page, checks, "report.html alone")
    print(f"browser test: {len(checks.failures)} failed, {time.monotonic() - started:.1f} s", flush=True)
    return 1 if checks.failures else 0


if __name__ == "__main__":
    sys.exit(main())

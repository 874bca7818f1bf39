#!/usr/bin/env python3
"""The README's quick start, run as written, and its quoted figures checked against the runs.

    /usr/bin/python3 tests/quickstart.py [WORK_FOLDER]

Runs, from the repository root, every line of the README's block between `<!-- quickstart -->` and
`<!-- /quickstart -->`, in order, with one change: an output folder `out/...` is written under
a new folder inside WORK_FOLDER instead (a temporary folder by default), so that the test never replaces a user's runs.
Every line must exit 0. Then what the README quotes must be what the runs print:
  - the verdict block of scenario D (between `<!-- verdict D -->` and `<!-- /verdict D -->`), line for
    line, less the report's path;
  - the 40 kg rider's miss, quoted inline in the README;
  - the designed gains quoted beside `ridersim design`;
  - the study's sweep.csv and report.html exist, one row per run.
Exit 0 when all of it holds; 1 with the differences otherwise.
"""
import csv
import pathlib
import re
import shlex
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
README = (ROOT / "README.md").read_text(encoding="utf-8")
problems = []


def between(text, start, end):
    match = re.search(re.escape(start) + r"(.*?)" + re.escape(end), text, re.S)
    if not match:
        sys.exit(f"README.md: no block between {start} and {end}")
    return match.group(1)


def fenced_lines(block):
    body = re.search(r"```[a-z]*\n(.*?)```", block, re.S)
    return [line.strip() for line in body.group(1).splitlines() if line.strip()]


def flat(text):
    """Text with its line breaks and indentation collapsed, as prose wraps it."""
    return re.sub(r"\s+", " ", text).strip()


def run_quick_start(work):
    outputs = {}
    for line in fenced_lines(between(README, "<!-- quickstart -->", "<!-- /quickstart -->")):
        args = shlex.split(line)
        args = [str(work / a[len("out/"):]) if a.startswith("out/") else a for a in args]
        print("$", line, flush=True)
        done = subprocess.run(args, cwd=ROOT, capture_output=True, text=True)
        if done.returncode != 0:
            problems.append(f"`{line}` exited {done.returncode}:\n{done.stderr[-2000:]}")
        outputs[line] = done.stdout
    return outputs


def output_of(outputs, *words):
    for line, out in outputs.items():
        if all(w in line.split() for w in words):
            return out
    problems.append(f"the quick start has no line with {' '.join(words)}")
    return ""


def check_verdict_d(outputs):
    quoted = fenced_lines(between(README, "<!-- verdict D -->", "<!-- /verdict D -->"))
    printed = [l.strip() for l in output_of(outputs, "out/D").splitlines() if l.strip()]
    keep = lambda lines: [l for l in lines if not l.startswith("report:")]
    if keep(quoted) != keep(printed):
        problems.append("scenario D's verdict differs from the README's:\n  README: "
                        + "\n          ".join(keep(quoted)) + "\n  run:    " + "\n          ".join(keep(printed)))


def check_quoted(outputs, words, pattern):
    """The README quotes `pattern` (a regex over its flattened prose); the run must print the same text."""
    match = re.search(pattern, flat(README))
    if not match:
        problems.append(f"README.md no longer quotes {pattern!r}")
        return
    quoted = match.group(1).replace("\u2212", "-")   # the README writes minus signs as U+2212
    printed = flat(output_of(outputs, *words))
    if quoted not in printed:
        problems.append(f"README quotes {quoted!r}; the run printed:\n{printed[:600]}")


def check_study(work):
    folder = work / "light"
    sweep = folder / "sweep.csv"
    if not sweep.is_file() or not (folder / "report.html").is_file():
        problems.append(f"the study wrote no sweep.csv and report.html in {folder}")
        return
    with sweep.open(newline="") as f:
        rows = list(csv.DictReader(f))
    if len(rows) != 32:
        problems.append(f"sweep.csv has {len(rows)} rows, the study has 32 runs")


def main():
    parent = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else None
    if parent:
        parent.mkdir(parents=True, exist_ok=True)
    # A fresh folder each time: a study folder from before would resume instead of running.
    work = pathlib.Path(tempfile.mkdtemp(prefix="quickstart-", dir=parent))
    outputs = run_quick_start(work.resolve())
    check_verdict_d(outputs)
    check_quoted(outputs, ["out/D-40kg"], r"`(safety: NOT triggered \(absolute: peak rise [0-9.]+ N against [0-9.]+ N\))`")
    check_quoted(outputs, ["design"], r"ridersim: (−?[0-9.]+, −?[0-9.]+, −?[0-9.]+, −?[0-9.]+)\)")
    check_study(work)
    if problems:
        print("\n\n".join(problems), file=sys.stderr)
        return 1
    print("quick start: every line ran and every quoted figure matches")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Ctrl-C during ridersim.run: KeyboardInterrupt within a second, and the run folder as it was."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from conftest import SHORT

SCRIPT = Path(__file__).with_name("interrupted_run.py")


def test_sigint_raises_keyboard_interrupt_soon_and_writes_nothing(in_tmp):
    folder = in_tmp / "run"
    child = subprocess.Popen([sys.executable, str(SCRIPT), str(SHORT), str(folder)], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, env=os.environ)
    try:
        ready = child.stdout.readline().split()
        assert ready and ready[0] == "ready", child.stderr.read()
        before = (folder / "summary.json").read_bytes()
        files = sorted(p.name for p in folder.iterdir())
        # Well into the simulation: building the model took most of the first run's time (the library
        # does not stop while it builds one; it stops within a chunk of simulated time once simulating).
        time.sleep(1.0 + 2 * float(ready[1]))
        sent = time.monotonic()
        child.send_signal(signal.SIGINT)
        child.wait(timeout=30)
        stopped = time.monotonic() - sent
    finally:
        child.kill()
        child.wait()
    print(f"SIGINT to KeyboardInterrupt and exit: {stopped:.3f} s")
    assert child.returncode == 42, child.stderr.read()
    assert stopped < 1.0
    # The previous run stays whole and alone: no staged files, no half-written table.
    assert (folder / "summary.json").read_bytes() == before
    assert sorted(p.name for p in folder.iterdir()) == files
    assert not any(p.name.endswith(".part") for p in folder.rglob("*"))

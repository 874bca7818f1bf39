"""scenarios/studies/notebook_example.py runs (on two riders, not 200) and draws its plot."""

import subprocess
import sys

from conftest import REPO

EXAMPLE = REPO / "scenarios" / "studies" / "notebook_example.py"


def test_the_notebook_example_draws_its_plot(in_tmp):
    done = subprocess.run([sys.executable, str(EXAMPLE), "2", "plot.png"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "of 2 crouches caught" in done.stdout
    assert (in_tmp / "plot.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert sorted(p.name for p in in_tmp.iterdir()) == ["plot.png"]  # the study's folder was temporary

"""Shared by the Python package's tests: the command line to compare with, and short shipped runs.

ctest sets RIDERSIM_CLI (the `ridersim` executable) and PYTHONPATH (the built package); run by hand:
  PYTHONPATH=build/release/python RIDERSIM_CLI=build/release/src/cli/ridersim \
    /usr/bin/python3 -m pytest tests/python
"""

import json
import os
import subprocess
from pathlib import Path

import pandas as pd
import pytest

import ridersim

REPO = Path(__file__).resolve().parents[2]
# The panic crouch at 3 s under an external 1.5 m/s set-point: the detectors fire, the driver has joints.
SHORT = REPO / "scenarios" / "D-short-panic-crouch.yaml"


def cli() -> str:
    path = os.environ.get("RIDERSIM_CLI", str(REPO / "build" / "release" / "src" / "cli" / "ridersim"))
    assert Path(path).is_file(), f"the ridersim executable is not at {path} (set RIDERSIM_CLI)"
    return path


def ridersim_cli(*args, check=True) -> subprocess.CompletedProcess:
    return subprocess.run([cli(), *args], capture_output=True, text=True, check=check)


def set_args(settings: dict) -> list:
    return [a for key, value in settings.items() for a in ("--set", f"{key}={value}")]


def read_summary(folder: Path) -> dict:
    return json.loads((folder / "summary.json").read_text())


# Wall-clock figures of a run, which no two runs share.
WALL_TIME_KEYS = {"breakdown_s", "wall_time_s", "simulated_s_per_wall_s", "pictures_wall_s", "replay_wall_s"}


def without_wall_times(summary: dict) -> dict:
    performance = {k: v for k, v in summary.get("performance", {}).items() if k not in WALL_TIME_KEYS}
    return {**summary, "performance": performance}


def read_table(path: Path) -> pd.DataFrame:
    """A run's CSV table as ridersim.Run holds it: indexed by its first column."""
    frame = pd.read_csv(path, float_precision="round_trip")
    return frame.set_index(frame.columns[0])


@pytest.fixture
def in_tmp(tmp_path, monkeypatch):
    """Runs the test in an empty folder of its own (and checks what is written into it)."""
    monkeypatch.chdir(tmp_path)
    return tmp_path

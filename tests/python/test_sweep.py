"""ridersim.sweep against `ridersim sweep`: the same study gives the same rows; a study stopped or
finished resumes from its folder."""

import json

import pandas as pd
import pytest

import ridersim
from conftest import SHORT, ridersim_cli

# Two riders, two sensor-noise seeds each: four one-second runs.
GRID = {"subject.mass_kg": [55, 85]}
SETTINGS = {"duration_s": 1}


def study_file(folder):
    path = folder / "two-riders.yaml"
    study = {"name": "two-riders", "scenario": str(SHORT), "set": SETTINGS,
             "grid": {"keys": GRID}, "repetitions": {"count": 2}}
    path.write_text(json.dumps(study))
    return path


def comparable(rows: pd.DataFrame) -> pd.DataFrame:
    return rows.drop(columns=["wall_time_s"])


def test_sweep_gives_the_command_lines_rows(in_tmp):
    study = study_file(in_tmp)
    ridersim_cli("sweep", str(study), "--out", "cli", "--jobs", "2")
    written = pd.read_csv(in_tmp / "cli" / "sweep.csv")
    rows = ridersim.sweep(study, jobs=2)
    assert len(rows) == 4 and list(rows.columns) == list(written.columns)
    pd.testing.assert_frame_equal(comparable(rows), comparable(written))
    # The same study from arguments instead of a file: the same runs.
    from_arguments = ridersim.sweep(SHORT, grid=GRID, repetitions=2, set=SETTINGS, jobs=2)
    pd.testing.assert_frame_equal(comparable(from_arguments), comparable(written))
    assert sorted(p.name for p in in_tmp.iterdir()) == ["cli", "two-riders.yaml"]  # outputs=None: no folder


def test_a_sweep_into_a_folder_resumes(in_tmp):
    first = ridersim.sweep(SHORT, grid={"subject.mass_kg": [60]}, set=SETTINGS, jobs=1, outputs="study")
    assert (in_tmp / "study" / "sweep.csv").is_file() and (in_tmp / "study" / "results").is_dir()
    again = ridersim.sweep(SHORT, grid={"subject.mass_kg": [60]}, set=SETTINGS, jobs=1, outputs="study")
    # Read back from results/, not run again: even the wall time is the first call's.
    pd.testing.assert_frame_equal(again, first)


def test_a_bad_key_in_a_grid_raises_naming_it(in_tmp):
    with pytest.raises(ridersim.InputError, match="subject.weight_kg"):
        ridersim.sweep(SHORT, grid={"subject.weight_kg": [60, 70]}, set=SETTINGS)

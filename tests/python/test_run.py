"""ridersim.run against `ridersim run`: the same scenario gives the same summary and the same tables."""

import math

import numpy as np
import pandas as pd
import pytest

import ridersim
from conftest import SHORT, read_summary, read_table, ridersim_cli, set_args, without_wall_times


def as_written(values: np.ndarray, digits: int) -> np.ndarray:
    """The values as the run's CSV writes them (%.<digits>g), read back."""
    return np.vectorize(lambda v: float(f"{v:.{digits}g}"))(values)


def assert_same_cells(python: pd.DataFrame, written: pd.DataFrame, digits: int):
    assert list(python.columns) == list(written.columns)
    assert python.shape == written.shape
    np.testing.assert_array_equal(as_written(python.index.to_numpy(), digits), written.index.to_numpy())
    np.testing.assert_array_equal(as_written(python.to_numpy(), digits), written.to_numpy())


def test_run_gives_the_command_lines_summary_and_tables(in_tmp):
    """Every summary value and every cell of the tables, against the run folder `ridersim run` wrote;
    and the folder outputs= writes holds the same files, byte for byte."""
    braking = {"safety.enabled": "true"}  # the crouch trips the 150 N detector: an event, a stop
    ridersim_cli("run", str(SHORT), "--out", "cli", *set_args(braking))
    run = ridersim.run(SHORT, set=braking, outputs=in_tmp / "python")
    written = read_summary(in_tmp / "cli")

    assert run.status == written["status"] == "complete"
    assert without_wall_times(run.summary) == without_wall_times(written)
    assert without_wall_times(read_summary(in_tmp / "python")) == without_wall_times(written)
    for name in ("timeseries", "joint_loads"):
        assert_same_cells(run.tables[name], read_table(in_tmp / "cli" / f"{name}.csv"), digits=9)
    assert list(run.load_cells.columns) == [c for c in run.timeseries.columns if c.startswith("load_cell_")] != []
    assert_same_cells(run.states, read_table(in_tmp / "cli" / "states.csv"), digits=17)
    events = pd.read_csv(in_tmp / "cli" / "events.csv", float_precision="round_trip", keep_default_na=False)
    assert list(run.events.reset_index()["event"]) == list(events["event"])
    assert list(run.events["detail"]) == list(events["detail"])
    times = np.array([float(f"{t:.6f}") for t in run.events.index])  # events.csv writes %.6f
    np.testing.assert_array_equal(times, events["time_s"])
    assert any(e.startswith("safety_trigger") for e in events["event"]), "the crouch should trip a detector"
    for file in ("timeseries.csv", "joint_loads.csv", "states.csv", "events.csv", "joint_angles.mot"):
        assert (in_tmp / "python" / file).read_bytes() == (in_tmp / "cli" / file).read_bytes(), file


def test_overrides_reach_the_run_as_set_does(in_tmp):
    """`set=` is `--set`: a lighter rider gives the command line's lighter run, not the file's."""
    settings = {"duration_s": 1, "subject.mass_kg": 55, "subject.sex": "female"}
    ridersim_cli("run", str(SHORT), "--out", "cli", *set_args(settings))
    run = ridersim.run(SHORT, set=settings)
    written = read_summary(in_tmp / "cli")
    assert run.end_time == pytest.approx(1.0)
    assert without_wall_times(run.summary) == {k: v for k, v in without_wall_times(written).items()
                                               if k in run.summary}
    assert set(written) - set(run.summary) <= {"outputs", "pictures", "opensim_model", "opensim_motion"}  # what only a folder has
    heavier = ridersim.run(SHORT, set={"duration_s": 1})
    assert heavier.summary["planar_model"]["M_kg"] - run.summary["planar_model"]["M_kg"] == pytest.approx(15)


def test_without_outputs_nothing_is_written(in_tmp):
    run = ridersim.run(SHORT, set={"duration_s": 0.2})
    assert run.status == "complete" and len(run.timeseries) > 10
    assert list(in_tmp.iterdir()) == []


@pytest.mark.parametrize("settings, key", [({"subject.mas_kg": 55}, "subject.mas_kg"),
                                           ({"subject.mass_kg": -5}, "subject.mass_kg")])
def test_a_bad_key_or_value_raises_the_command_lines_error(in_tmp, settings, key):
    with pytest.raises(ridersim.InputError) as raised:
        ridersim.run(SHORT, set=settings, outputs="never")
    assert isinstance(raised.value, ValueError)
    assert key in str(raised.value)
    assert any(d["key"] == key for d in raised.value.diagnostics)
    cli = ridersim_cli("run", str(SHORT), "--out", "never", *set_args(settings), check=False)
    assert cli.returncode == 2
    assert str(raised.value) in cli.stderr
    assert not (in_tmp / "never").exists()

"""ridersim.scale, design and population against the command line and the study they serve."""

import io
import json

import numpy as np
import pandas as pd
import pytest

import ridersim
from conftest import REPO, ridersim_cli

POPULATION = REPO / "bodies" / "population" / "us-adults-nhanes.yaml"


def six_digits(values):
    return np.vectorize(lambda v: float(f"{v:.6g}"))(np.asarray(values, dtype=float))


@pytest.mark.parametrize("table", ["winter", "deleva"])
def test_scale_gives_the_command_lines_segments(table):
    segments = ridersim.scale(1.62, 55, "female", table)
    printed = pd.read_csv(io.StringIO(ridersim_cli("scale", "--height", "1.62", "--mass", "55", "--sex", "female",
                                                   "--table", table, "--format", "csv").stdout), index_col="segment")
    assert list(segments.index) == list(printed.index)
    assert segments["mass_kg"].sum() == pytest.approx(55)
    for column in printed.columns:
        np.testing.assert_array_equal(six_digits(segments[column]), printed[column].to_numpy(), err_msg=column)


def test_scale_raises_naming_the_bad_argument():
    with pytest.raises(ridersim.InputError, match="sex"):
        ridersim.scale(1.7, 70, "unknown", "winter")
    with pytest.raises(ridersim.InputError, match="mass_kg"):
        ridersim.scale(1.7, 700, "male", "winter")


def test_design_gives_the_command_lines_gains_and_poles():
    poles = "-6±1.5i,-12±2i"
    design = ridersim.design(poles=poles)
    printed = json.loads(ridersim_cli("design", "--poles", poles, "--json").stdout)
    np.testing.assert_array_equal(design.gains, printed["gains"])
    np.testing.assert_array_equal(design.closed_loop_eigenvalues,
                                  [complex(re, im) for re, im in printed["closed_loop_eigenvalues"]])
    np.testing.assert_array_equal(design.modes["natural_frequency_rad_s"], printed["natural_frequencies_rad_s"])
    # The closed loop has the poles asked for.
    asked = sorted([complex(-6, 1.5), complex(-6, -1.5), complex(-12, 2), complex(-12, -2)], key=lambda c: (c.real, c.imag))
    got = sorted(design.closed_loop_eigenvalues, key=lambda c: (c.real, c.imag))
    np.testing.assert_allclose(got, asked, atol=1e-6)
    with pytest.raises(ridersim.InputError, match="poles"):
        ridersim.design(poles="-5±1i")  # two poles, four needed


def test_population_draws_a_studys_riders():
    riders = ridersim.population(POPULATION, 40, seed=2026)
    assert (riders["sex"] == "male").sum() == 20 and (riders["sex"] == "female").sum() == 20
    assert ridersim.population(POPULATION, 40, seed=2026).equals(riders)
    assert not ridersim.population(POPULATION, 40, seed=7).equals(riders)
    # NHANES 2015-2018: men are taller and heavier on average.
    by_sex = riders.groupby("sex").mean(numeric_only=True)
    assert by_sex.loc["male", "height_m"] > by_sex.loc["female", "height_m"] + 0.05
    assert 1.4 < riders["height_m"].min() and riders["height_m"].max() < 2.2

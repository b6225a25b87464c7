"""The sweep setting reaches the runs in geartrain.sweep and in a study's tasks: ``fixed_state`` equals one-point
sweeps (each from its static solution) bit for bit, ``continuation_down`` starts cold at the top of the range,
a study spec's ``sweep`` key cuts tasks without warm-up points (``fixed_state``) or in decreasing order
(``continuation_down``), and an unknown setting is a clear error."""

import numpy as np
import pytest

import geartrain
from geartrain.spec import SpecError, load
from geartrain.tasks import run_segment, segment_tasks

OMEGAS = [1.2, 1.25, 1.3]
WINDOW = dict(transient_periods=20, periods=20)


def samples_by_omega(result):
    return [result["sample_u"][result["sample_omega"] == w] for w in result["omega"]]


@pytest.fixture(scope="module")
def case_a():
    return geartrain.case_params("A")


@pytest.fixture(scope="module")
def singles(case_a):
    """u_I(nT) of a one-point sweep of each Omega_I: the run from its static solution."""
    return [geartrain.sweep(case_a, [w], segments=1, **WINDOW)["sample_u"] for w in OMEGAS]


@pytest.mark.parametrize("segments", [1, 2])
def test_fixed_state_equals_one_point_sweeps_bit_for_bit(case_a, singles, segments):
    s = geartrain.sweep(case_a, OMEGAS, sweep="fixed_state", segments=segments, **WINDOW)
    for w, got, single in zip(OMEGAS, samples_by_omega(s), singles):
        assert got.size == 20
        np.testing.assert_array_equal(got, single, err_msg=f"Omega {w}, {segments} segments")


def test_continuation_down_starts_cold_at_the_top(case_a, singles):
    down = samples_by_omega(geartrain.sweep(case_a, OMEGAS, sweep="continuation_down", segments=1, **WINDOW))
    up = samples_by_omega(geartrain.sweep(case_a, OMEGAS, sweep="continuation_up", segments=1, **WINDOW))
    np.testing.assert_array_equal(down[2], singles[2])
    np.testing.assert_array_equal(up[0], singles[0])
    assert not np.array_equal(down[0], singles[0])
    assert not np.array_equal(up[2], singles[2])


def test_an_unknown_setting_is_a_value_error_naming_the_allowed_ones(case_a):
    with pytest.raises(ValueError) as e:
        geartrain.sweep(case_a, OMEGAS, sweep="up", **WINDOW)
    for word in ["sweep", "up", "continuation_up", "continuation_down", "fixed_state"]:
        assert word in str(e.value)
    with pytest.raises(ValueError, match="fixed_stat"):
        geartrain.segment_ranges(OMEGAS, 2, "fixed_stat")


def spec_file(tmp_path, setting):
    text = f"""
name = "setting"
case = "A"
transient_periods = 20
periods = 20
segments = 2
overlap = 1
sweep = "{setting}"

[omega]
values = [1.2, 1.25, 1.3]
"""
    path = tmp_path / f"{setting}.toml"
    path.write_text(text)
    return load(str(path))


def test_a_spec_fixed_state_runs_no_warm_up_and_equals_the_sweep(tmp_path, singles):
    study = spec_file(tmp_path, "fixed_state")
    assert study.window.sweep == "fixed_state"
    tasks = segment_tasks(0, {}, study.sweeps[0].params, study.omegas, study.window)
    assert len(tasks) == 2
    assert all(t.run == t.kept for t in tasks)
    points = {}
    for t in tasks:
        _, samples = run_segment(t)
        for w, group in samples.groupby("omega"):
            points[w] = group.sort_values("n")["u"].to_numpy()
    for w, single in zip(OMEGAS, singles):
        np.testing.assert_array_equal(points[w], single)


def test_a_spec_continuation_down_cuts_segments_from_the_top(tmp_path):
    down = spec_file(tmp_path, "continuation_down")
    up = spec_file(tmp_path, "continuation_up")
    down_tasks = segment_tasks(0, {}, down.sweeps[0].params, down.omegas, down.window)
    up_tasks = segment_tasks(0, {}, up.sweeps[0].params, up.omegas, up.window)
    # the first segment holds the top of the range when sweeping down, the bottom when sweeping up
    assert max(down_tasks[0].kept) == 1.3 and 1.2 not in down_tasks[0].kept
    assert min(up_tasks[0].kept) == 1.2 and 1.3 not in up_tasks[0].kept
    # the later segment runs one warm-up point beyond its kept ones, on the side it continues from
    assert len(down_tasks[1].run) == len(down_tasks[1].kept) + 1
    assert max(down_tasks[1].run) > max(down_tasks[1].kept)
    assert min(up_tasks[1].run) < min(up_tasks[1].kept)


def test_a_spec_with_an_unknown_setting_is_a_spec_error(tmp_path):
    with pytest.raises(SpecError, match="`sweep` = 'down' is not one of 'continuation_up'"):
        spec_file(tmp_path, "down")

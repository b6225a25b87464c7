"""examples/drivetrain/diagnose_current.py (MODEL.md §15.6): the motor current of the drive train Motor -> GearTrain
-> Load through the packaged FMUs as a diagnosis sensor, on a tiny grid (5 healthy runs, the sweep 0 and q_max; the
example itself needs at least 20 healthy runs)."""

import math
import sys

import numpy as np
import pytest
from conftest import REPO, packaged_fmu

import geartrain

sys.path.insert(0, str(REPO / "examples" / "drivetrain"))
import diagnose_current as dc  # noqa: E402

SETTLE = 3.5  # [s] the example's default
REVOLUTIONS = 8


@pytest.fixture(scope="module")
def tiny_study(tmp_path_factory):
    for model in ("GearTrain", "Motor", "Load"):
        packaged_fmu(model)
    directory = tmp_path_factory.mktemp("diagnose_current")
    q_max = geartrain.deepest_crack_mm()
    specs = dc.run_specs(5, 1, 1, q_max)
    records = [dc.record(s, SETTLE, REVOLUTIONS, str(directory))[0] for s in specs]
    return specs, records, dc.study(records, specs, 0.1, REVOLUTIONS, 1)


def test_the_runs_record_whole_revolutions_of_the_input_shaft_at_the_set_speed(tiny_study):
    specs, records, _ = tiny_study
    assert [s[0] for s in specs] == ["healthy"] * 5 + ["sweep"] * 2
    for s, r in zip(specs, records):
        # 10 revolutions recorded after the settling time, at 8 samples per stage-I mesh period
        assert len(r["phi"]) == round((REVOLUTIONS + 2) / dc.MOTOR_HZ / dc.STEP)
        assert r["t"][0] > SETTLE
        turns = (r["phi"][-1] - r["phi"][0]) / (2 * math.pi)
        assert turns == pytest.approx(REVOLUTIONS + 2, abs=0.01)
        # the torque-producing current of the motor carries the gearbox input torque (torque_constant = 1 N.m/A):
        # 7.01 A at the nominal load (measured: 7.0126 A), in proportion to the load's factor
        assert np.mean(r["current"]) == pytest.approx(7.01 * s[1], rel=0.01)


def test_the_indicators_are_those_of_the_averaged_current(tiny_study):
    specs, records, result = tiny_study
    # without noise, the study's indicators of a run are condition_indicators of its synchronous average over the
    # 8 revolutions from the first reference, against the healthy averages
    quiet = dc.study(records, specs, 0.0, REVOLUTIONS, 1)["current"]["values"]
    rng = np.random.default_rng(0)
    averages = [dc.averaged(r["current"], r["phi"], 0.0, rng, REVOLUTIONS) for r in records]
    assert all(a.shape == (dc.SAMPLES_PER_REVOLUTION,) for a in averages)
    healthy = averages[:5]
    for a, values in zip(averages, quiet):
        assert geartrain.condition_indicators(a, dc.Z_I1, healthy=healthy) == pytest.approx(values)
    # the averaged current of the last sweep run is not that of the healthy sweep point
    assert np.max(np.abs(averages[-1] - averages[-2])) > 1e-4


def test_the_deepest_crack_raises_fm4_and_na4_of_the_current_above_the_healthy_band(tiny_study):
    _, _, result = tiny_study
    current = result["current"]
    for name in ("FM4", "NA4"):
        band = current["detection"][name]
        assert band["runs"] == 5 and math.isfinite(band["upper"])
        # measured: FM4 2.0-2.2 healthy, 5.0 at q_max; NA4 about 2 healthy, 200 at q_max (20 healthy runs, 0.1 mm
        # steps: the example's default run)
        assert current["values"][-1][name] > band["upper"], name

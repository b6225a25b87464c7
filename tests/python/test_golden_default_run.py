"""The golden default run through FMPy: the paper case with every start value at its default, FMPy's CS master at the
<DefaultExperiment> step (1e-4 s) to 0.05 s, every output compared with tests/data/default_run.csv (recorded through
the C ABI before the drivetrain ports were added; see tests/golden_default_run.rs).

Comparison: |a - b| <= 1e-9 * max(|b|, 1e-6 * max_t |b| of the column): values below a millionth of their column's
largest magnitude are compared on that absolute floor; a column that is zero throughout must stay exactly zero."""

import csv
from pathlib import Path

import numpy as np
from fmpy import simulate_fmu

GOLDEN = Path(__file__).resolve().parents[1] / "data" / "default_run.csv"
H = 1e-4
STOP = 0.05
RECORD_EVERY = 10
RTOL = 1e-9
FLOOR = 1e-6


def test_default_run_matches_the_recording(fmu_path):
    with open(GOLDEN, newline="") as f:
        rows = list(csv.reader(f))
    names, golden = rows[0], np.array([[float(c) for c in r] for r in rows[1:]])
    result = simulate_fmu(
        str(fmu_path), fmi_type="CoSimulation", stop_time=STOP, output_interval=H, output=names[1:]
    )
    assert len(result) == round(STOP / H) + 1
    assert_matches_recording(result[::RECORD_EVERY], names, golden)


def assert_matches_recording(recorded, names, golden):
    """Every column of an FMPy result on the recording's time grid equals the recording within RTOL (on the
    column's floor); a column that is zero throughout stays exactly zero."""
    assert len(recorded) == len(golden)
    assert np.array_equal(np.asarray(recorded["time"]), golden[:, 0])
    worst = (0.0, "")
    for c, name in enumerate(names[1:], start=1):
        got = np.asarray(recorded[name], dtype=np.float64)
        want = golden[:, c]
        denominator = np.maximum(np.abs(want), FLOOR * np.abs(want).max())
        exact = denominator == 0.0
        assert np.array_equal(got[exact], want[exact]), name
        error = np.abs(got[~exact] - want[~exact]) / denominator[~exact]
        if error.size:
            assert error.max() <= RTOL, f"{name}: relative difference {error.max():e}"
            worst = max(worst, (float(error.max()), name))
    print(f"largest relative difference {worst[0]:e} ({worst[1]})")

"""The three-FMU drive train Motor -> GearTrain (speed_torque) -> Load of examples/drivetrain/ through the real masters:
libcosim runs it from the OSP system structure, the FMPy master (Jacobi, over the SSD's connections) gives the same
slow signals at the same communication step, the system is stable at the default step and at 10x it, the SSP archive
holds the SSD, the parameter set it binds and the three FMUs (tests/python/test_ssp.py runs the archives in the
masters that read SSP), and the motor current proxy's spectrum in steady operation carries the crack's shaft-order
harmonics (the project's line-presence rule) where the healthy one does not."""

import sys
import zipfile

import numpy as np
import pytest
from conftest import REPO

pytest.importorskip("libcosimpy")
sys.path.insert(0, str(REPO / "examples" / "drivetrain"))
import run  # noqa: E402

RUN_UP, STOP = run.scenario(short=True)
RATIO = (100 / 29) * (90 / 36) * (1 + 100 / 28)  # the kinematic ratio of Table 1's teeth
SLOW = ["motor_w", "motor_tau", "gear_w_out", "load_tau"]


@pytest.fixture(scope="module")
def healthy():
    return run.run_libcosim(RUN_UP, STOP, 0.0)


@pytest.fixture(scope="module")
def cracked():
    return run.run_libcosim(RUN_UP, STOP, run.CRACK)


def test_ssd_and_osp_structure_bond_the_same_variables():
    _, connections = run.read_ssd()
    bonds = {(a, x, b, y) for a, x, b, y in connections}
    assert bonds == {
        ("motor", "shaft.w", "gearbox", "w_in"),
        ("gearbox", "input_shaft.tau", "motor", "shaft.tau"),
        ("gearbox", "output_shaft.w", "load", "flange.w"),
        ("load", "flange.tau", "gearbox", "T_out"),
    }


def test_ssp_archive_holds_the_ssd_the_set_and_the_fmus(tmp_path):
    with zipfile.ZipFile(run.write_ssp(tmp_path)) as z:
        names = set(z.namelist())
    assert names == {"SystemStructure.ssd", "resources/healthy.ssv", "resources/Motor.fmu", "resources/GearTrain.fmu",
                     "resources/Load.fmu"}


def test_libcosim_runs_the_system_to_the_set_point(healthy):
    window = run.steady(healthy, RUN_UP)
    w = healthy["motor_w"][window]
    assert np.all(np.isfinite([healthy[n] for n, _, _ in run.SIGNALS]))
    # The motor holds 40 Hz; the gearbox output turns at the kinematic ratio; the load takes T0 + c w^2 = 265 N.m.
    assert abs(np.mean(w) / run.W_SET - 1) < 1e-3, np.mean(w)
    ratio = np.mean(w) / np.mean(healthy["gear_w_out"][window])
    assert abs(ratio / RATIO - 1) < 1e-3, ratio
    assert abs(np.mean(healthy["load_tau"][window]) / 265 - 1) < 0.01


def test_fmpy_master_matches_libcosim(healthy):
    """Same step, same exchange (Jacobi): after the first 0.05 s (the masters' initialisations differ: libcosim
    propagates the start values through the connections before the first step, the FMPy master once), the slow
    signals agree within 1 % of their range."""
    reference = run.run_fmpy(RUN_UP, STOP, 0.0)
    after = healthy["t"] >= 0.05
    for name in SLOW:
        a, b = healthy[name][after], reference[name][after]
        scale = np.max(np.abs(a))
        assert np.max(np.abs(a - b)) <= 1e-2 * scale, (name, np.max(np.abs(a - b)), scale)


def test_ten_times_the_default_step_stays_stable(healthy):
    """At h = 1e-3 s (10x) the FMPy master runs through and the steady means match the default step's within
    0.1 %; the measured steady speed ripple stays below 0.1 % of the speed."""
    coarse = run.run_fmpy(RUN_UP, STOP, 0.0, step=10 * run.STEP)
    fine_w, coarse_w = run.steady(healthy, RUN_UP), run.steady(coarse, RUN_UP)
    for name in ["motor_w", "gear_w_out", "load_tau"]:
        fine_mean, coarse_mean = np.mean(healthy[name][fine_w]), np.mean(coarse[name][coarse_w])
        assert abs(coarse_mean / fine_mean - 1) < 1e-3, (name, coarse_mean, fine_mean)
    assert np.std(coarse["motor_w"][coarse_w]) < 1e-3 * run.W_SET


def test_crack_shows_in_the_motor_current(healthy, cracked):
    """Line presence (peak within +-1 bin of the line >= 10x the median of +-20 neighbouring bins without the peak's
    +-2): the cracked current carries f_d, 2 f_d, 3 f_d and the sidebands f_I +- f_d, the healthy one none of them.
    The steady window (the last second of the short run) starts 1.5 s after the run-up, when the drive's own 16 Hz
    mode has decayed below the crack's lines (README of examples/drivetrain)."""
    lines = {case: {label: ratio for label, _, ratio, _ in run.line_table(r, RUN_UP)} for case, r in
             [("healthy", healthy), ("cracked", cracked)]}
    print(lines)
    for label in ["1f_d", "2f_d", "3f_d", "f_I - f_d", "f_I + f_d"]:
        assert lines["cracked"][label] >= 10, (label, lines)
        assert lines["healthy"][label] < 10, (label, lines)

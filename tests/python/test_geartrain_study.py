"""Studies on dask.distributed (python -m geartrain.study): a tiny study on a 2-worker LocalCluster gives the points
of `gearsim bifurcation` for the same Omega_I values and segments bit for bit; it resumes; failed points are
recorded; bad input exits with code 2 before any work starts, writing nothing."""

import csv
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import geartrain
from geartrain.tasks import SegmentTask, Window, run_segment

REPO = Path(__file__).resolve().parents[2]
GEARSIM = REPO / "target" / "release" / "gearsim"

# case B, five Omega_I in two segments (the second warm-started 3 points early), 20 + 20 mesh periods
TINY = """
name = "tiny"
case = "B"
transient_periods = 20
periods = 20
segments = 2

[omega]
start = 0.8
stop = 1.0
step = 0.05
"""


def study(spec: Path, out: Path, *extra: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "geartrain.study", str(spec), "--out", str(out), "--no-progress", *extra],
        capture_output=True,
        text=True,
        timeout=600,
    )


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    root = tmp_path_factory.mktemp("study")
    spec = root / "tiny.toml"
    spec.write_text(TINY)
    run = study(spec, root / "out", "--workers", "2")
    assert run.returncode == 0, run.stderr
    return spec, root / "out", run


def test_tiny_study_equals_gearsim_bifurcation_bit_for_bit(tiny, tmp_path):
    _, out, run = tiny
    assert "on 2 workers" in run.stderr
    if not GEARSIM.exists():
        subprocess.run(["cargo", "build", "--release", "-p", "gearsim"], cwd=REPO, check=True)
    cli = tmp_path / "bif"
    subprocess.run(
        [str(GEARSIM), "bifurcation", "--case", "B", "--omega", "0.8:1.0:0.05", "--segments", "2",
         "--transient-periods", "20", "--periods", "20", "--out", str(cli)],
        check=True, capture_output=True,
    )
    points = pd.read_parquet(out / "points.parquet")
    with open(cli / "regimes.csv") as f:
        regimes = list(csv.DictReader(f))
    assert len(points) == len(regimes) == 5
    for row, (_, p) in zip(regimes, points.iterrows()):
        assert float(row["omega"]) == p["omega"]
        assert row["regime"] == p["regime"]
        lyap = float(row["lyapunov"]) if row["lyapunov"] else math.nan
        assert (math.isnan(lyap) and math.isnan(p["lyapunov"])) or lyap == p["lyapunov"]
    # the Poincaré samples u_I(nT), every one of them, in the CLI's order per Omega_I
    with open(cli / "points.csv") as f:
        cli_samples = [(float(r["omega"]), float(r["u"])) for r in csv.DictReader(f)]
    samples = pd.read_parquet(out / "samples.parquet").sort_values(["omega", "n"], kind="stable")
    by_omega = {}
    for w, u in cli_samples:
        by_omega.setdefault(w, []).append(u)
    assert sum(len(v) for v in by_omega.values()) == len(samples) == 5 * 20
    for w, group in samples.groupby("omega"):
        np.testing.assert_array_equal(group["u"].to_numpy(), np.array(by_omega[w]))


@pytest.mark.parametrize("transient, flags", [("auto", []), ("full", ["--full-transient"])])
def test_sweep_transient_modes_equal_gearsim_bifurcation(transient, flags, tmp_path):
    """geartrain.sweep(transient=…) is the computation of `gearsim bifurcation` with and without --full-transient:
    the same regimes, discarded periods and Poincaré samples, bit for bit."""
    if not GEARSIM.exists():
        subprocess.run(["cargo", "build", "--release", "-p", "gearsim"], cwd=REPO, check=True)
    # periodic-1 points (case B): excitation-locked over the full 400-period window, so "auto" keeps short transients
    omegas = geartrain.omega_range(0.45, 0.55, 0.05)
    s = geartrain.sweep(geartrain.case_params("B"), omegas, segments=1, transient=transient)
    cli = tmp_path / "bif"
    subprocess.run(
        [str(GEARSIM), "bifurcation", "--case", "B", "--omega", "0.45:0.55:0.05", "--segments", "1", *flags,
         "--out", str(cli)],
        check=True, capture_output=True,
    )
    with open(cli / "diagnostics.csv") as f:
        diagnostics = list(csv.DictReader(f))
    assert [r["regime"] for r in diagnostics] == list(s["regime"])
    assert [int(r["transient_periods"]) for r in diagnostics] == list(s["transient_periods"])
    # the classical Runge-Kutta method below the stiffness ratio 300 (Omega_I < 0.52), Dormand-Prince above
    assert [r["method"] for r in diagnostics] == list(s["method"]) == ["rk43", "rk43", "dopri5"]
    if transient == "full":
        assert all(p == 400 for p in s["transient_periods"])
    else:
        # from the static solution and from each locked neighbour: the short try passed the locked test
        assert all(p < 400 for p in s["transient_periods"])
    with open(cli / "points.csv") as f:
        cli_u = [float(r["u"]) for r in csv.DictReader(f)]
    np.testing.assert_array_equal(s["sample_u"], np.array(cli_u))


def test_sweep_tolerances_equal_gearsim_bifurcation(tmp_path):
    """geartrain.sweep(rtol=…, atol=…) is `gearsim bifurcation --rtol … --atol …`, bit for bit; the defaults are
    rtol 1e-4, atol 1e-6 (as the CLI's), and tighter tolerances take more right-hand sides."""
    if not GEARSIM.exists():
        subprocess.run(["cargo", "build", "--release", "-p", "gearsim"], cwd=REPO, check=True)
    window = dict(segments=1, transient_periods=5, periods=8)
    tight = geartrain.sweep(geartrain.case_params("A"), [1.5], rtol=1e-6, atol=1e-9, **window)
    stated = geartrain.sweep(geartrain.case_params("A"), [1.5], rtol=1e-4, atol=1e-6, **window)
    default = geartrain.sweep(geartrain.case_params("A"), [1.5], **window)
    np.testing.assert_array_equal(default["sample_u"], stated["sample_u"])
    assert tight["rhs_calls"][0] > default["rhs_calls"][0]
    cli = tmp_path / "bif"
    subprocess.run(
        [str(GEARSIM), "bifurcation", "--case", "A", "--omega", "1.5:1.5:0.1", "--segments", "1",
         "--transient-periods", "5", "--periods", "8", "--rtol", "1e-6", "--atol", "1e-9", "--out", str(cli)],
        check=True, capture_output=True,
    )
    with open(cli / "points.csv") as f:
        cli_u = [float(r["u"]) for r in csv.DictReader(f)]
    np.testing.assert_array_equal(tight["sample_u"], np.array(cli_u))


def test_tables_and_rerun_resumes(tiny):
    spec, out, _ = tiny
    points = pd.read_parquet(out / "points.parquet")
    for column in ["sweep", "omega", "regime", "family", "lyapunov", "locked_ratio", "u_amplitude", "reason"]:
        assert column in points
    assert (points["n_samples"] == 20).all()
    samples = pd.read_parquet(out / "samples.parquet")
    u = samples[samples["omega"] == points["omega"].iloc[0]]["u"]
    assert points["u_amplitude"].iloc[0] == pytest.approx(0.5 * (u.max() - u.min()))
    # a rerun skips every finished task and keeps the points
    again = study(spec, out, "--workers", "1")
    assert again.returncode == 0, again.stderr
    import json

    summary = json.loads((out / "summary.json").read_text())
    assert summary["tasks_run"] == 0 and summary["tasks_skipped"] == 2
    pd.testing.assert_frame_equal(pd.read_parquet(out / "points.parquet"), points)
    # a lost task file is recomputed, alone
    lost = sorted((out / "tasks").glob("*seg001.points.parquet"))[0]
    lost.unlink()
    third = study(spec, out, "--workers", "1")
    assert third.returncode == 0, third.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["tasks_run"] == 1 and summary["tasks_skipped"] == 1
    pd.testing.assert_frame_equal(
        pd.read_parquet(out / "points.parquet").drop(columns=["task_seconds", "task_cpu_seconds"]),
        points.drop(columns=["task_seconds", "task_cpu_seconds"]),
    )


def test_a_failing_task_records_its_points_and_reason():
    bad = geartrain.default_params()
    bad["operating"]["damping_ratio"] = 3.0  # rejected by the model inside the task
    task = SegmentTask("t", 0, (("operating.damping_ratio", 3.0),), bad, (0.9, 1.0), (0.9, 1.0),
                       Window(8, 8, 1e3, "continuation_up", 1, 3))
    points, samples = run_segment(task)
    assert list(points["regime"]) == ["failed", "failed"]
    assert "operating.damping_ratio" in points["reason"].iloc[0] and "[0, 1]" in points["reason"].iloc[0]
    assert len(samples) == 0


def test_diverged_points_are_recorded_and_the_study_goes_on(tmp_path):
    spec = tmp_path / "diverge.toml"
    spec.write_text(TINY.replace("segments = 2", "segments = 1\ndivergence_bound = 1e-9"))
    run = study(spec, tmp_path / "out", "--workers", "1")
    assert run.returncode == 0, run.stderr
    points = pd.read_parquet(tmp_path / "out" / "points.parquet")
    assert (points["regime"] == "diverged").all() and len(points) == 5
    assert points["reason"].str.contains("divergence bound").all()


def test_grid_study_draws_a_regime_map(tmp_path):
    spec = tmp_path / "grid.toml"
    spec.write_text(TINY.replace("segments = 2", "segments = 1\ntransient_periods = 8\nperiods = 8")
                    .replace("transient_periods = 20\nperiods = 20\n", "")
                    + '\n[grid]\n"crack.length_mm" = [0.0, 1.0]\n')
    run = study(spec, tmp_path / "out", "--workers", "2")
    assert run.returncode == 0, run.stderr
    png = tmp_path / "out" / "map_crack.length_mm.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    points = pd.read_parquet(tmp_path / "out" / "points.parquet")
    assert sorted(points["crack.length_mm"].unique()) == [0.0, 1.0]


@pytest.mark.parametrize(
    "change, extra, words",
    [
        ('\n[grid]\n"operating.dampin_ratio" = [0.05]\n', [], ["unknown study parameter `operating.dampin_ratio`", "operating.damping_ratio"]),
        ('\n[grid]\n"operating.damping_ratio" = [0.05, 1.5]\n', [], ["operating.damping_ratio = 1.5", "[0, 1]"]),
        ('\n[grid]\n"operating.damping_ratio" = []\n', [], ["empty list"]),
        ("", ["--scheduler", "tcp://127.0.0.1:9", "--connect-timeout", "2"], ["scheduler `tcp://127.0.0.1:9` cannot be reached"]),
        ("@omega-step", [], ["step must be finite and > 0"]),
        ("", ["@file-out"], ["cannot be written"]),
    ],
)
def test_bad_input_exits_2_before_any_work_writing_nothing(tmp_path, change, extra, words):
    text = TINY.replace("step = 0.05", "step = 0.0") if change == "@omega-step" else TINY + change
    spec = tmp_path / "bad.toml"
    spec.write_text(text)
    out = tmp_path / "out"
    if extra == ["@file-out"]:
        (tmp_path / "a_file").write_text("")
        out, extra = tmp_path / "a_file" / "out", []
    run = study(spec, out, *extra)
    assert run.returncode == 2, run.stderr
    for w in words:
        assert w in run.stderr
    assert not out.exists()
    assert "Traceback" not in run.stderr

"""The readings study (python -m geartrain.readings): its Halton design fills the strata of its axes, repeats
with its seed and keeps its prefix, the design puts the named te_phase readings first and balances the levels, the claims of
the report follow from the rows they are given (each can fail), and a tiny run writes its tables into a
comparison.md between its own markers."""

import subprocess
import sys

import numpy as np

from geartrain import fidelity
from geartrain.calibrate import CALIBRATION_BEGIN, add_section
from geartrain.readings import BEGIN, DESIGN, END, NAMED, claims, design, halton


def test_halton_fills_the_strata_repeats_with_its_seed_and_keeps_its_prefix():
    x = halton(27, 5, seed=22)
    assert x.shape == (27, 5) and ((x >= 0) & (x < 1)).all()
    # base 2: the first 16 points one in each sixteenth; base 3: the first 27 one in each 27th
    assert sorted(np.floor(x[:16, 0] * 16).astype(int)) == list(range(16))
    assert sorted(np.floor(x[:, 1] * 27).astype(int)) == list(range(27))
    assert np.array_equal(x, halton(27, 5, seed=22))
    assert np.array_equal(x[:10], halton(10, 5, seed=22))
    assert not np.array_equal(x, halton(27, 5, seed=23))


def test_design_puts_the_named_readings_first_and_balances_the_levels():
    d = design(32, seed=1)
    assert [r["te_phase"] for r in d[:3]] == list(NAMED) and d[0]["te_phase"] == "pair_entry"
    assert all(r["operating.damping_ratio"] == 0.07 and r["options.friction_window"] == "pair_entry" for r in d[:3])
    lhs = d[3:]
    assert all(-np.pi <= r["te_phase"] <= np.pi and 0.04 <= r["operating.damping_ratio"] <= 0.10 for r in lhs)
    for i in DESIGN[2:]:  # 32 points: balanced to within one in bases 5, 7 and 11
        assert abs(sum(r[i.parameter] == i.levels[1] for r in lhs) - 16) <= 2, i.parameter


def verdict(mean, jump, high):
    return fidelity.Verdict(boundaries=[jump, high], references=[0.56, 1.88], one_sided=[False, False],
                            mean_abs_error=mean, mean_abs_error_with_one_sided=mean, jump=jump, intervals=[],
                            unmatched_reference=0, unmatched_simulated=0)


def row(mean, jump, high, chaos=False):
    return {"verdict": verdict(mean, jump, high), "high": high, "chaos": chaos, "scattered": False,
            "objective": mean}


def test_the_claims_follow_the_rows_and_can_fail():
    # jump falls as 2T→QP rises (opposite directions), never both within 0.03, no chaos in the window
    apart = [row(0.10, 0.625, 1.735), row(0.05, 0.555, 1.815), row(0.04, 0.515, 1.885)]
    held = {c: apart for c in "ABC"}
    holds = [ok for _, ok, _ in claims(apart, held, 0.56, 1.88)]
    assert holds == [True, True, True, True]
    # a reading with both boundaries right, the same direction and chaos everywhere: every claim fails
    closed = [row(0.02, 0.57, 1.87, chaos=True), row(0.05, 0.60, 1.90, chaos=True), row(0.08, 0.65, 1.95, chaos=True)]
    holds = [ok for _, ok, _ in claims(closed, {c: closed for c in "ABC"}, 0.56, 1.88)]
    assert holds == [False, False, False, False]


def test_the_readings_section_sits_beside_the_calibrations(tmp_path):
    path = tmp_path / "comparison.md"
    path.write_text("# Comparison\n", encoding="utf-8")
    add_section(str(path), ["calibration"])
    add_section(str(path), ["first"], BEGIN, END)
    add_section(str(path), ["second"], BEGIN, END)
    text = path.read_text(encoding="utf-8")
    assert text.count(BEGIN) == 1 and text.count(CALIBRATION_BEGIN) == 1
    assert "calibration" in text and "second" in text and "first" not in text


def test_a_tiny_study_writes_both_tables_into_comparison_md(tmp_path):
    # two Omega_I values, 4 + 8 mesh periods, two Halton readings, one held out: the pipeline, not the fidelity
    comparison = tmp_path / "comparison.md"
    comparison.write_text("# Comparison\n", encoding="utf-8")
    out = tmp_path / "readings"
    args = [sys.executable, "-m", "geartrain.readings", "--out", str(out), "--samples", "2", "--held-out", "1",
            "--omega-start", "0.6", "--omega-stop", "0.65", "--omega-step", "0.05", "--transient-periods", "4",
            "--periods", "8", "--segments", "1", "--no-progress", "--workers", "2", "--comparison", str(comparison)]
    r = subprocess.run(args, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    section = comparison.read_text(encoding="utf-8").split(BEGIN, 1)[1].split(END, 1)[0]
    assert section.count("(default)") == 2  # in the case-A table and in the held-out table
    assert "| 0 | pair_entry, ζ 0.070 (default) |" in section
    assert "**Verdict:" in section and "Claims, evaluated" in section
    assert (out / "readings.json").is_file()
    # a rerun resumes: nothing is swept again and the section is replaced, not repeated
    r = subprocess.run(args, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert comparison.read_text(encoding="utf-8").count(BEGIN) == 1


def test_bad_arguments_exit_2_before_any_work(tmp_path):
    out = tmp_path / "r"
    r = subprocess.run([sys.executable, "-m", "geartrain.readings", "--out", str(out), "--held-out", "0"],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "--held-out = 0" in r.stderr and not out.exists()

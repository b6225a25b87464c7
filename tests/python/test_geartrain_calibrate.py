"""The calibration's shared pieces: the paper's single-point observations come from the one table in the Rust
library (the table `gearsim reproduce` judges), and the summary section it adds to a comparison.md replaces an
earlier one instead of piling up."""

import subprocess
import sys

from geartrain import paper_observations
from geartrain.calibrate import CALIBRATION_BEGIN, CALIBRATION_END, add_section


def test_observations_are_the_papers_figures_7_and_12():
    # MODEL.md §7: Fig. 7 (case B) at seven Omega_I, Fig. 12 (case C) at six, the crack sidebands at 0.6 only
    b, c = paper_observations("B"), paper_observations("C")
    assert [o["omega"] for o in b] == [0.62, 0.8, 1.08, 1.13, 1.5, 1.78, 2.1]
    assert [o["omega"] for o in c] == [0.6, 0.9, 1.0, 1.7, 1.85, 2.0]
    assert paper_observations("A") == []
    assert b[0]["regime"] == "chaotic" and b[2]["regime"] == "2T-quasi-periodic" and b[6]["only"]
    assert [o["omega"] for o in c if "f_I+f_d" in o["lines"]] == [0.6]


def test_a_second_calibration_replaces_the_first_section(tmp_path):
    path = tmp_path / "comparison.md"
    path.write_text("# Comparison\n\nour intervals\n", encoding="utf-8")
    add_section(str(path), ["## Fidelity calibration", "first"])
    add_section(str(path), ["## Fidelity calibration", "second"])
    text = path.read_text(encoding="utf-8")
    assert text.startswith("# Comparison\n\nour intervals\n")
    assert text.count(CALIBRATION_BEGIN) == 1 and text.count(CALIBRATION_END) == 1
    assert "second" in text and "first" not in text


def test_a_missing_comparison_file_exits_2_before_any_work(tmp_path):
    out = tmp_path / "cal"
    r = subprocess.run([sys.executable, "-m", "geartrain.calibrate", "--out", str(out), "--comparison",
                        str(tmp_path / "nope.md")], capture_output=True, text=True)
    assert r.returncode == 2
    assert "--comparison" in r.stderr and "nope.md" in r.stderr
    assert not out.exists()


def test_a_tiny_calibration_puts_its_summary_into_comparison_md(tmp_path):
    # three Omega_I values, 4 + 8 mesh periods, no search round: the pipeline, not the fidelity
    comparison = tmp_path / "comparison.md"
    comparison.write_text("# Comparison\n\nour intervals\n", encoding="utf-8")
    out = tmp_path / "cal"
    r = subprocess.run([sys.executable, "-m", "geartrain.calibrate", "--out", str(out), "--rounds", "0",
                        "--omega-start", "0.8", "--omega-stop", "0.9", "--omega-step", "0.05",
                        "--transient-periods", "4", "--periods", "8", "--no-progress", "--workers", "2",
                        "--comparison", str(comparison)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    text = comparison.read_text(encoding="utf-8")
    section = text.split(CALIBRATION_BEGIN, 1)[1].split(CALIBRATION_END, 1)[0]
    assert "| A | searched |" in section and "| B | held out |" in section and "| C | held out |" in section
    assert "**Verdict: the held-out figures" in section
    assert (out / "calibration.md").is_file() and (out / "calibration.png").is_file()

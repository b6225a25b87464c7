"""The map-shape labelling (docs/MODEL.md §13) in geartrain.sweep's result: a label of the documented vocabulary
per point with its spread, clusters and thickness, the same as `gearsim bifurcation` writes to diagnostics.csv."""

import csv
import math
import re
import subprocess
from pathlib import Path

import numpy as np

import geartrain

REPO = Path(__file__).resolve().parents[2]
GEARSIM = REPO / "target" / "release" / "gearsim"
LABEL = re.compile(r"^(periodic-\d+|quasi-periodic|\d+T-quasi-periodic|scattered)$")


def test_sweep_reports_the_shape_of_every_point_as_the_cli_does(tmp_path):
    window = dict(segments=1, transient_periods=20, periods=20)
    s = geartrain.sweep(geartrain.case_params("A"), [1.2, 1.3], **window)
    assert len(s["shape"]) == 2
    for label, spread, clusters, thickness in zip(s["shape"], s["shape_spread"], s["shape_clusters"],
                                                  s["shape_thickness"]):
        assert LABEL.match(label), label
        assert spread >= 0 and clusters >= 1 and 0 <= thickness <= 1
    if not GEARSIM.exists():
        subprocess.run(["cargo", "build", "--release", "-p", "gearsim"], cwd=REPO, check=True)
    cli = tmp_path / "bif"
    subprocess.run(
        [str(GEARSIM), "bifurcation", "--case", "A", "--omega", "1.2:1.3:0.1", "--segments", "1",
         "--transient-periods", "20", "--periods", "20", "--out", str(cli)],
        check=True, capture_output=True,
    )
    with open(cli / "diagnostics.csv") as f:
        rows = list(csv.DictReader(f))
    assert [r["shape"] for r in rows] == list(s["shape"])
    assert [int(r["shape_clusters"]) for r in rows] == list(s["shape_clusters"])
    np.testing.assert_array_equal([float(r["shape_spread"]) for r in rows], s["shape_spread"])
    assert all(not math.isnan(float(r["shape_thickness"])) for r in rows)

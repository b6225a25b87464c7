"""linux64 and win64 give the same numbers bit for bit: one FMI call sequence (tests/driver/fmi2_sequence.c, built
with gcc and with mingw) on the packaged GearTrain.so natively and on GearTrain.dll under wine
(tests/wine/run.sh). 0.5 s of the default case (Omega raised by half at 0.25 s): far beyond the ~0.2 s after which
the trajectories parted when each platform used its own C math library."""

import math
import shutil
import subprocess
from pathlib import Path
from urllib.parse import quote

import pytest
from conftest import REPO

STEPS = 500
H = 1e-3  # [s]
DRIVER = REPO / "tests" / "driver" / "fmi2_sequence.c"
WINE_RUN = REPO / "tests" / "wine" / "run.sh"
BUILD = REPO / "target" / "driver"

def real_outputs(model_description):
    return [str(v.valueReference) for v in model_description.modelVariables
            if v.causality == "output" and v.type == "Real"]


def sequence_args(model_description, library, resource_uri):
    return [str(library), model_description.guid, resource_uri, str(STEPS), repr(H), *real_outputs(model_description)]


@pytest.fixture(scope="module")
def linux64_run(model_description, unzipdir):
    BUILD.mkdir(parents=True, exist_ok=True)
    exe = BUILD / "fmi2_sequence"
    subprocess.run(["gcc", "-O2", "-Wall", "-Werror", "-o", str(exe), str(DRIVER), "-ldl"], check=True)
    library = unzipdir / "binaries" / "linux64" / "GearTrain.so"
    uri = (unzipdir / "resources").as_uri()
    done = subprocess.run([str(exe), *sequence_args(model_description, library, uri)],
                          check=True, capture_output=True, text=True)
    return done.stdout.splitlines()


def windows_path(path: Path) -> str:
    """The path as wine's drive Z: (the Unix root) shows it to a Windows program."""
    return "Z:" + str(path).replace("/", "\\")


@pytest.fixture(scope="module")
def win64_run(model_description, unzipdir):
    for tool in ("wine", "x86_64-w64-mingw32-gcc"):
        assert shutil.which(tool), f"{tool} is missing: scripts/toolchains.sh installs it"
    BUILD.mkdir(parents=True, exist_ok=True)
    exe = BUILD / "fmi2_sequence.exe"
    subprocess.run(["x86_64-w64-mingw32-gcc", "-O2", "-Wall", "-Werror", "-o", str(exe), str(DRIVER)], check=True)
    library = unzipdir / "binaries" / "win64" / "GearTrain.dll"
    assert library.exists(), "the FMU has no win64 binary"
    # file:///Z:/…/with%20space%20100%25/resources: a drive letter and percent escapes, decoded by the DLL.
    uri = "file:///Z:" + quote(str(unzipdir / "resources"))
    done = subprocess.run([str(WINE_RUN), str(exe),
                           *sequence_args(model_description, windows_path(library), uri)],
                          check=True, capture_output=True, text=True)
    return done.stdout.splitlines()


def check_sequence(lines):
    """The run has every step, its values are finite and move, and the restored second half repeats the first."""
    assert len(lines) == STEPS + 1 + (STEPS - STEPS // 2), len(lines)
    restored = lines.index("restored")
    first, again = lines[:restored], lines[restored + 1:]
    assert again == first[STEPS // 2:]
    values = [[float(x) for x in line.split("|")[1].split()] for line in first]
    assert all(math.isfinite(x) for row in values for x in row)
    x_i = [row[0] for row in values]
    assert max(x_i) - min(x_i) > 0.0


def test_linux64_sequence_runs(linux64_run):
    check_sequence(linux64_run)


def test_win64_sequence_runs_under_wine(win64_run):
    check_sequence(win64_run)


def test_linux64_and_win64_outputs_are_bit_identical(linux64_run, win64_run):
    assert len(linux64_run) == len(win64_run)
    for step, (a, b) in enumerate(zip(linux64_run, win64_run)):
        assert a == b, f"line {step} differs:\nlinux64 {a}\nwin64   {b}"

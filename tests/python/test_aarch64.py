"""The aarch64-linux library of the FMI 3.0 archives: an aarch64 ELF whose newest GLIBC symbol version is at most
2.17, and the golden default run through its FMI 3.0 C ABI under qemu-aarch64 equal, bit for bit, to the same run
through the x86_64-linux library natively and to tests/data/default_run.csv. The driver is tests/driver/fmi3_golden.c,
built with gcc for x86-64 and with zig (the .venv's ziglang, as the linux64 build uses) for aarch64 against glibc
2.17; qemu-aarch64-static runs it on Debian's aarch64 C library (libc6-arm64-cross, /usr/aarch64-linux-gnu).
scripts/toolchains.sh installs all of it."""

import csv
import re
import shutil
import struct
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from conftest import REPO, packaged_fmu
from fmpy import read_model_description

DRIVER = REPO / "tests" / "driver" / "fmi3_golden.c"
BUILD = REPO / "target" / "driver"
AARCH64_SYSROOT = "/usr/aarch64-linux-gnu"
GLIBC_FLOOR = (2, 17)
# The golden run of tests/golden_default_run.rs: DefaultExperiment step, 500 steps, every 10th recorded.
STEPS, H, RECORD_EVERY = 500, 1e-4, 10


@pytest.fixture(scope="module")
def fmi3_dir(tmp_path_factory):
    fmu = packaged_fmu("GearTrain").with_name("GearTrain-fmi3.fmu")
    directory = tmp_path_factory.mktemp("GearTrain-fmi3")
    with zipfile.ZipFile(fmu) as z:
        z.extractall(directory)
    return directory


@pytest.fixture(scope="module")
def library(fmi3_dir):
    return fmi3_dir / "binaries" / "aarch64-linux" / "GearTrain.so"


def test_library_is_an_aarch64_elf(library):
    described = subprocess.run(["file", "-b", str(library)], check=True, capture_output=True, text=True).stdout
    print(described)
    assert described.startswith("ELF 64-bit LSB shared object, ARM aarch64"), described
    assert "stripped" in described and "not stripped" not in described, described


def test_newest_glibc_symbol_is_at_most_2_17(library):
    symbols = subprocess.run(["readelf", "-W", "--dyn-syms", str(library)], check=True, capture_output=True,
                             text=True).stdout
    versions = {tuple(int(x) for x in v.split(".")) for v in re.findall(r"@GLIBC_([0-9.]+)", symbols)}
    assert versions, "the library links no glibc symbol"
    print("newest GLIBC symbol:", ".".join(map(str, max(versions))))
    assert max(versions) <= GLIBC_FLOOR, sorted(versions)
    assert len(re.findall(r" fmi3[A-Za-z0-9]+$", symbols, re.MULTILINE)) == 75


def outputs(model_description):
    """The driver's output arguments (f:VR:N, e:VR:N) and the FMI 2.0 names of their elements, in order."""
    arguments, names = [], []
    for v in model_description.modelVariables:
        if v.causality != "output":
            continue
        n = int(v.dimensions[0].start) if v.dimensions else 1
        kind = {"Float64": "f", "Enumeration": "e"}[v.type]
        arguments.append(f"{kind}:{v.valueReference}:{n}")
        names.extend([f"{v.name}{k + 1}" for k in range(n)] if v.dimensions else [v.name])
    return arguments, names


def run(command, model_description):
    arguments, _ = outputs(model_description)
    done = subprocess.run([*command, model_description.instantiationToken, str(STEPS), repr(H), str(RECORD_EVERY),
                           *arguments], check=True, capture_output=True, text=True)
    return done.stdout.splitlines()


@pytest.fixture(scope="module")
def model_description3(fmi3_dir):
    return read_model_description(str(fmi3_dir / "modelDescription.xml"))


@pytest.fixture(scope="module")
def x86_64_run(fmi3_dir, model_description3):
    BUILD.mkdir(parents=True, exist_ok=True)
    exe = BUILD / "fmi3_golden"
    subprocess.run(["gcc", "-O2", "-Wall", "-Werror", "-o", str(exe), str(DRIVER), "-ldl"], check=True)
    library = fmi3_dir / "binaries" / "x86_64-linux" / "GearTrain.so"
    return run([str(exe), str(library)], model_description3)


@pytest.fixture(scope="module")
def aarch64_run(library, model_description3):
    qemu = shutil.which("qemu-aarch64-static") or shutil.which("qemu-aarch64")
    assert qemu, "qemu-aarch64 is missing: scripts/toolchains.sh installs qemu-user-static"
    assert Path(AARCH64_SYSROOT, "lib").is_dir(), \
        "the aarch64 C library is missing: scripts/toolchains.sh installs libc6-arm64-cross"
    BUILD.mkdir(parents=True, exist_ok=True)
    exe = BUILD / "fmi3_golden-aarch64"
    venv_python = REPO / ".venv" / "bin" / "python"
    subprocess.run([str(venv_python if venv_python.exists() else sys.executable), "-m", "ziglang", "cc",
                    "-target", "aarch64-linux-gnu.2.17", "-O2", "-Wall", "-Werror", "-o", str(exe), str(DRIVER),
                    "-ldl"], check=True)
    return run([qemu, "-L", AARCH64_SYSROOT, str(exe), str(library)], model_description3)


def test_aarch64_and_x86_64_runs_are_bit_identical(x86_64_run, aarch64_run):
    assert len(x86_64_run) == STEPS // RECORD_EVERY + 1
    assert aarch64_run == x86_64_run


def decode(lines, model_description):
    """The driver's rows as floats (doubles from their bits, enumerations from their codes)."""
    arguments, _ = outputs(model_description)
    kinds = ["f"] + [a[0] for a in arguments for _ in range(int(a.rsplit(":", 1)[1]))]
    rows = []
    for line in lines:
        fields = line.split()
        assert len(fields) == len(kinds)
        rows.append([struct.unpack(">d", bytes.fromhex(x))[0] if k == "f" else float(int(x))
                     for k, x in zip(kinds, fields)])
    return np.array(rows)


def test_aarch64_run_equals_the_recording_bit_for_bit(aarch64_run, model_description3):
    with open(REPO / "tests" / "data" / "default_run.csv", newline="") as f:
        rows = list(csv.reader(f))
    header, recorded = rows[0], np.array([[float(c) for c in r] for r in rows[1:]])
    _, names = outputs(model_description3)
    # the recorded columns come first (outputs added since are not in the recording, as in tests/golden_default_run.rs)
    assert header == ["time", *names[: len(header) - 1]]
    got = decode(aarch64_run, model_description3)[:, : len(header)]
    assert got.shape == recorded.shape
    assert np.array_equal(got, recorded)

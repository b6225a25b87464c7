"""Binary hygiene of binaries/linux64/GearTrain.so: only fmi2* symbols are exported, and it needs only the C
runtime."""

import re
import shutil
import subprocess

import pytest


@pytest.fixture(scope="module")
def shared_object(unzipdir):
    return unzipdir / "binaries" / "linux64" / "GearTrain.so"


@pytest.mark.skipif(shutil.which("nm") is None, reason="binutils nm is not installed")
def test_only_fmi2_symbols_are_exported(shared_object):
    out = subprocess.run(["nm", "-D", "--defined-only", str(shared_object)], check=True, capture_output=True, text=True)
    symbols = [line.split()[-1] for line in out.stdout.splitlines() if line.strip()]
    assert len(symbols) == 34, symbols  # the 25 common + 9 Co-Simulation functions of FMI 2.0
    assert all(s.startswith("fmi2") for s in symbols), [s for s in symbols if not s.startswith("fmi2")]


@pytest.mark.skipif(shutil.which("ldd") is None, reason="ldd is not available")
def test_needs_only_the_c_runtime(shared_object):
    out = subprocess.run(["ldd", str(shared_object)], check=True, capture_output=True, text=True).stdout
    libraries = {re.split(r"\s", line.strip())[0] for line in out.splitlines() if line.strip()}
    allowed = re.compile(r"^(linux-vdso\.so\.1|/lib64/ld-linux-x86-64\.so\.2|lib(c|m|gcc_s|pthread|dl)\.so\.\d+)$")
    assert all(allowed.match(lib) for lib in libraries), libraries

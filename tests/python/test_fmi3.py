"""The FMI 3.0 archives (GearTrain-fmi3.fmu, Motor-fmi3.fmu, Load-fmi3.fmu) in the importers: FMPy's validation finds
nothing, FMPy simulates each one, fmu-manipulation-toolbox's checker finds no error; the GearTrain archive gives the
golden default run (tests/data/default_run.csv) bit for bit, per-planet quantities as arrays of four, and carries
the same library as the FMI 2.0 archive plus aarch64-linux."""

import csv
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from conftest import MODELS, packaged_fmu
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

GOLDEN = Path(__file__).resolve().parents[1] / "data" / "default_run.csv"
PLATFORM_TUPLES = ["x86_64-linux", "x86_64-windows", "aarch64-linux"]
FMI3_SIZE_LIMIT = 4 * 1024 * 1024  # [bytes]: the bound for the FMI 3.0 GearTrain archive


def fmi3_fmu(model: str) -> Path:
    """target/fmu/<model>-fmi3.fmu, which `cargo xtask fmu` writes beside <model>.fmu."""
    return packaged_fmu(model).with_name(f"{model}-fmi3.fmu")


@pytest.mark.parametrize("model", MODELS)
def test_validate_fmu_finds_no_problem(model):
    assert validate_fmu(str(fmi3_fmu(model))) == []


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_simulates_the_default_experiment(model):
    path = fmi3_fmu(model)
    md = read_model_description(str(path))
    assert md.fmiVersion == "3.0" and md.coSimulation is not None and md.modelExchange is None
    result = simulate_fmu(str(path), fmi_type="CoSimulation")
    stop = md.defaultExperiment.stopTime
    assert result["time"][-1] == pytest.approx(float(stop))
    for name in result.dtype.names:
        assert np.all(np.isfinite(result[name])), name


@pytest.mark.parametrize("model", MODELS)
def test_fmutool_check_reports_no_error(model):
    fmutool = shutil.which("fmutool") or str(Path(sys.executable).parent / "fmutool")
    done = subprocess.run([fmutool, "-input", str(fmi3_fmu(model)), "-check"], capture_output=True, text=True)
    output = done.stdout + done.stderr
    assert done.returncode == 0, output
    assert "This FMU seems to be compliant with FMI-3.0" in output, output
    assert "No semantic error against the FMI-3 standard" in output, output
    assert "ERROR" not in output, output


@pytest.mark.parametrize("model", MODELS)
def test_archive_carries_every_platform(model):
    with zipfile.ZipFile(fmi3_fmu(model)) as z:
        names = set(z.namelist())
    extension = {"x86_64-linux": "so", "x86_64-windows": "dll", "aarch64-linux": "so"}
    assert {f"binaries/{t}/{model}.{extension[t]}" for t in PLATFORM_TUPLES} <= names, names
    assert not any(n.startswith("binaries/linux64") for n in names)


def test_one_library_serves_both_archives():
    """The x86-64 libraries of the two GearTrain archives are the same bytes (one cdylib exports fmi2* and fmi3*)."""
    with zipfile.ZipFile(packaged_fmu("GearTrain")) as fmi2, zipfile.ZipFile(fmi3_fmu("GearTrain")) as fmi3:
        assert fmi2.read("binaries/linux64/GearTrain.so") == fmi3.read("binaries/x86_64-linux/GearTrain.so")
        assert fmi2.read("binaries/win64/GearTrain.dll") == fmi3.read("binaries/x86_64-windows/GearTrain.dll")


def test_fmi3_geartrain_is_at_most_4_mb():
    size = fmi3_fmu("GearTrain").stat().st_size
    print(f"GearTrain-fmi3.fmu: {size} bytes")
    assert size <= FMI3_SIZE_LIMIT, size


def test_per_planet_quantities_are_arrays_of_four():
    md = read_model_description(str(fmi3_fmu("GearTrain")))
    by_name = {v.name: v for v in md.modelVariables}
    for name in ["x_sp", "x_rp", "F_sp", "k_rp", "T_flash_sp", "contact_sp", "alpha.p"]:
        v = by_name[name]
        assert [int(d.start) for d in v.dimensions] == [4], name
    assert by_name["contact_sp"].type == "Enumeration" and by_name["contact_sp"].declaredType.name == "ContactState"
    assert by_name["time"].causality == "independent" and by_name["time"].valueReference == 0
    references = [v.valueReference for v in md.modelVariables]
    assert len(references) == len(set(references)), "value references are unique across types"


def golden():
    with open(GOLDEN, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(c) for c in r] for r in rows[1:]])


def fmi2_columns(result, model_description):
    """The FMI 3.0 result's columns under the FMI 2.0 names: array `x_sp` element k is `x_sp<k>`."""
    columns = {}
    for v in model_description.modelVariables:
        if v.causality != "output" or v.name not in result.dtype.names:
            continue
        values = np.asarray(result[v.name])
        if v.dimensions:
            for k in range(values.shape[1]):
                columns[f"{v.name}{k + 1}"] = values[:, k]
        else:
            columns[v.name] = values
    return columns


def test_default_run_equals_the_recording_bit_for_bit():
    """FMPy's CS master on the FMI 3.0 GearTrain at the <DefaultExperiment> step to 0.05 s: every output equals the
    recording of tests/golden_default_run.rs (shortest round-trip decimals) exactly."""
    path = fmi3_fmu("GearTrain")
    names, recorded = golden()
    md = read_model_description(str(path))
    result = simulate_fmu(str(path), fmi_type="CoSimulation", stop_time=0.05, output_interval=1e-4)
    columns = fmi2_columns(result[::10], md)
    assert np.array_equal(np.asarray(result["time"][::10]), recorded[:, 0])
    # every recorded output is there (outputs added since are not in the recording, as in tests/golden_default_run.rs)
    assert set(names[1:]) <= set(columns), set(names[1:]) - set(columns)
    for c, name in enumerate(names[1:], start=1):
        assert np.array_equal(columns[name].astype(np.float64), recorded[:, c]), name

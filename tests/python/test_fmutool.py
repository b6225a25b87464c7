"""fmu-manipulation-toolbox's checker: the XSD and the semantic FMI 2.0 rules, for every packaged FMU."""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import MODELS, packaged_fmu


@pytest.mark.parametrize("model", MODELS)
def test_fmutool_check_reports_no_error(model):
    fmu_path = packaged_fmu(model)
    fmutool = shutil.which("fmutool") or str(Path(sys.executable).parent / "fmutool")
    done = subprocess.run([fmutool, "-input", str(fmu_path), "-check"], capture_output=True, text=True)
    output = done.stdout + done.stderr
    assert done.returncode == 0, output
    assert "This FMU seems to be compliant with FMI-2.0" in output, output
    assert "No semantic error against the FMI-2 standard" in output, output
    assert "ERROR" not in output, output

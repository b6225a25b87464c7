"""The flange terminals of the three FMUs (terminalsAndIcons/terminalsAndIcons.xml, optional in FMI 2.0.4, the FMI
3.0 schema): every archive carries its file, the file validates against the FMI 3.0 terminals schema FMPy bundles,
and fmu-manipulation-toolbox 2.0's terminal reader (`terminals.Terminals`, the one its fmusplit uses to aggregate
links into terminal connections) finds the flange plugs, takes the plugs of a bond as compatible (same kind and
matching rule) and connects them into exactly the variable pairs of the drive train's SSD; `fmutool -summary` lists
them."""

import os
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import fmpy
import pytest
from conftest import MODELS, REPO, packaged_fmu
from fmpy import extract
from lxml import etree

sys.path.insert(0, str(REPO / "examples" / "drivetrain"))
import run  # noqa: E402

ARCHIVE_PATH = "terminalsAndIcons/terminalsAndIcons.xml"
KIND = "geartrain.rotational_flange.downstream_power"  # the §14.4 convention: tau * w > 0 flows motor -> load
SCHEMA = os.path.join(os.path.dirname(fmpy.__file__), "schema", "fmi3", "fmi3TerminalsAndIcons.xsd")
# The flange terminals of each FMU (their OSP port names).
FLANGES = {"GearTrain": ["input_flange", "output_flange"], "Motor": ["shaft"], "Load": ["flange"]}


@pytest.fixture(scope="module")
def terminals(tmp_path_factory):
    """{model: fmu_manipulation_toolbox Terminals} of each packaged FMU, read from its extracted archive."""
    from fmu_manipulation_toolbox.terminals import Terminals

    return {m: Terminals(extract(str(packaged_fmu(m)), unzipdir=str(tmp_path_factory.mktemp(m)))) for m in MODELS}


@pytest.mark.parametrize("model", MODELS)
def test_terminals_file_validates_against_the_fmi3_schema(model):
    schema = etree.XMLSchema(file=SCHEMA)
    with zipfile.ZipFile(packaged_fmu(model)) as z:
        document = etree.fromstring(z.read(ARCHIVE_PATH))
    assert schema.validate(document), schema.error_log
    # The check can fail: a terminal without its required matching rule is refused.
    broken = etree.fromstring(etree.tostring(document))
    del broken.find("Terminals/Terminal").attrib["matchingRule"]
    assert not schema.validate(broken)


@pytest.mark.parametrize("model", MODELS)
def test_toolbox_reads_the_flange_plugs(model, terminals):
    found = terminals[model]
    assert [t.name for t in found] == FLANGES[model]
    for terminal in found:
        assert (terminal.kind, terminal.matching) == (KIND, "plug")
        assert sorted(terminal.members) == ["tau", "w"]


def test_toolbox_connects_the_bonds_of_the_drive_train(terminals):
    """The plugs on either side of each bond are compatible (Terminal.__eq__: kind and matching rule), and
    Terminal.connect pairs their members by name into the SSD's connections (in either direction)."""
    bonds = [(("motor", "Motor", "shaft"), ("gearbox", "GearTrain", "input_flange")),
             (("gearbox", "GearTrain", "output_flange"), ("load", "Load", "flange"))]
    pairs = set()
    for (a, model_a, name_a), (b, model_b, name_b) in bonds:
        ta, tb = terminals[model_a][name_a], terminals[model_b][name_b]
        assert ta == tb
        pairs |= {frozenset([(a, x), (b, y)]) for x, y in ta.connect(tb)}
    _, connections = run.read_ssd()
    assert pairs == {frozenset([(a, x), (b, y)]) for a, x, b, y in connections}


@pytest.mark.parametrize("model", MODELS)
def test_fmutool_summary_lists_the_flange_terminals(model):
    fmutool = shutil.which("fmutool") or str(Path(sys.executable).parent / "fmutool")
    done = subprocess.run([fmutool, "-input", str(packaged_fmu(model)), "-summary"], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    listed = re.findall(r"\|  - (\S+) \(2 signals, (\S+)\)", done.stdout + done.stderr)
    assert listed == [(name, KIND) for name in FLANGES[model]], done.stdout + done.stderr

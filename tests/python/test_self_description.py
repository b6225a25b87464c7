"""What the packaged FMU tells a user without this repository: release attributes, layout image, documentation whose
every link resolves inside the archive, the licences of every crate in the binary, the commented paper case that
loads to the default results, the reference result that FMPy reproduces, a reproducible archive, tunable
parameters through FMPy, and a clear error when the resources folder is missing."""

import csv
import html.parser
import io
import os
import re
import shutil
import subprocess
import zipfile
from pathlib import Path, PurePosixPath

import numpy as np
import pytest
from conftest import MODELS, REPO, packaged_fmu
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from test_golden_default_run import assert_matches_recording

REFERENCE = "extra/org.fmi-standard.fmi-ls-ref"
# The cargo package of each FMU (xtask/src/fmus.rs) and the Rust target of each FMI platform (xtask/src/platforms.rs).
PACKAGES = {"GearTrain": "geartrain-fmu", "Motor": "motor-fmu", "Load": "load-fmu"}
TARGETS = {"linux64": "x86_64-unknown-linux-gnu", "win64": "x86_64-pc-windows-gnu"}


def platforms_of(fmu: Path) -> list[str]:
    """The FMI platforms whose binaries the archive holds."""
    with zipfile.ZipFile(fmu) as z:
        return sorted({n.split("/")[1] for n in z.namelist() if n.startswith("binaries/") and n.count("/") == 2})


def repackage(fmu: Path, env=None):
    """`cargo xtask fmu` for the platforms `fmu` holds (so that a packaging while iterating compares like with like)."""
    platforms = [arg for p in platforms_of(fmu) for arg in ("--platform", p)]
    subprocess.run(["cargo", "xtask", "fmu", *platforms], cwd=REPO, check=True, capture_output=True, env=env)


@pytest.fixture(scope="module")
def archive(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        return {name: z.read(name) for name in z.namelist()}


def test_release_attributes_are_stamped(model_description):
    md = model_description
    assert md.author == "The GearTrain authors"
    assert md.license.startswith("MIT OR Apache-2.0")
    assert re.fullmatch(r"Copyright \(c\) \d{4} The GearTrain authors", md.copyright)
    cargo = (REPO / "Cargo.toml").read_text()
    version = re.search(r'^version = "([^"]+)"', cargo, re.M).group(1)
    assert md.version == version
    assert md.generationTool == f"GearTrain {version} (cargo xtask fmu)"
    assert re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", md.generationDateAndTime)


def test_the_archive_holds_the_self_description(archive):
    for name in [
        "model.png",
        "documentation/index.html",
        "documentation/licenses/index.html",
        "resources/paper_case.toml",
        f"{REFERENCE}/GearTrain_ref.csv",
        f"{REFERENCE}/GearTrain_ref.opt",
    ]:
        assert name in archive, name
    assert archive["model.png"][:8] == b"\x89PNG\r\n\x1a\n"
    page = archive["documentation/index.html"].decode()
    assert "Influences of Tooth Crack on Dynamic Characteristics of a Multi-Stage Gear Transmission System" in page
    assert "19(12), 121004, 2024" in page
    for section in ["Ports and sign conventions", "Modes", "FMPy example", "Parameter file", "Variables"]:
        assert section in page, section
    # The assumption numbers of the parameter table link to their rows of the rendered model documentation.
    table = page[page.index('id="parameter-file"') : page.index('id="variables"')]
    assert re.search(r'<a href="#model-A\d+">A\d+</a>', table), "no assumption link in the parameter table"
    assert not re.search(r"[(,] ?A\d+\)", re.sub(r"<a [^>]*>A\d+</a>", "", table)), "an unlinked assumption number"


class Links(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.links, self.ids = [], set()

    def handle_starttag(self, tag, attrs):
        for key, value in attrs:
            if key in ("href", "src"):
                self.links.append(value)
            if key == "id":
                self.ids.add(value)


def test_every_link_resolves_inside_the_archive(archive):
    pages = {name: data.decode() for name, data in archive.items() if name.endswith(".html")}
    parsed = {}
    for name, text in pages.items():
        parsed[name] = Links()
        parsed[name].feed(text)
    checked = 0
    for name, links in parsed.items():
        for link in links.links:
            assert not link.startswith("/") and "://" not in link or link.startswith("https://"), (name, link)
            if link.startswith("https://"):
                continue
            path, _, anchor = link.partition("#")
            target = name if not path else str(PurePosixPath(os.path.normpath(PurePosixPath(name).parent / path)))
            assert target in archive, f"{name} links to {link}, not in the archive"
            if anchor:
                assert anchor in parsed[target].ids, f"{name} links to #{anchor}, no such id in {target}"
            checked += 1
    assert checked > 100


def test_no_text_points_to_a_file_the_fmu_does_not_contain(archive):
    for name, data in archive.items():
        if not name.endswith((".xml", ".html", ".toml", ".txt", ".csv", ".opt")):
            continue
        text = data.decode()
        if name == "documentation/index.html":
            # Allowed only as the text of a link into the rendered model documentation.
            text = re.sub(r'<a href="#model-[^"]*">[^<]*</a>', "", text)
        assert "MODEL.md" not in text, (name, text[max(0, text.find("MODEL.md") - 80) : text.find("MODEL.md") + 80])


@pytest.mark.parametrize("model", MODELS)
def test_every_crate_of_the_binaries_has_its_licence_texts(model):
    fmu = packaged_fmu(model)
    with zipfile.ZipFile(fmu) as z:
        archive = {name: z.read(name) for name in z.namelist()}
    package = PACKAGES[model]
    crates = set()
    for platform in platforms_of(fmu):
        tree = subprocess.run(
            ["cargo", "tree", "--offline", "-p", package, "-e", "normal", "--prefix", "none", "--format", "{p}",
             "--target", TARGETS[platform]],
            cwd=REPO, check=True, capture_output=True, text=True,
        ).stdout
        crates |= {tuple(line.split()[:2]) for line in tree.splitlines() if line.strip()}
    assert len(crates) > (40 if model == "GearTrain" else 5)
    listing = archive["documentation/licenses/index.html"].decode()
    for name, version in crates:
        folder = f"documentation/licenses/{name}-{version.lstrip('v')}/"
        files = [n for n in archive if n.startswith(folder)]
        assert files, f"no licence text of {name} {version}"
        assert f"<td>{name}</td>" in listing, name
    own = f"documentation/licenses/{package}-" + next(v for n, v in crates if n == package).lstrip("v")
    assert archive[f"{own}/LICENSE-MIT"] == (REPO / "LICENSE-MIT").read_bytes()
    assert archive[f"{own}/LICENSE-APACHE"] == (REPO / "LICENSE-APACHE").read_bytes()


# The source file of each FMU crate whose modification time makes cargo compile and link that crate again.
CRATE_ROOTS = {"GearTrain": "src/lib.rs", "Motor": "fmus/motor/src/lib.rs", "Load": "fmus/load/src/lib.rs"}


def test_two_builds_of_one_commit_give_the_same_bytes(fmu_path):
    first = {model: packaged_fmu(model).read_bytes() for model in MODELS}
    # A second build, not only a second packaging: the FMU crates are compiled and linked again on every platform
    # (a linker or strip that wrote the current time into a binary would show here).
    for source in CRATE_ROOTS.values():
        os.utime(REPO / source)
    repackage(fmu_path)
    for model in MODELS:
        assert packaged_fmu(model).read_bytes() == first[model], model
        with zipfile.ZipFile(io.BytesIO(first[model])) as z:
            infos = z.infolist()
            assert len({i.date_time for i in infos}) == 1
            assert {i.external_attr >> 16 for i in infos} == {0o100644}


def test_source_date_epoch_sets_the_generation_time(tmp_path):
    env = dict(os.environ, SOURCE_DATE_EPOCH="1709251199", CARGO_TARGET_DIR=str(REPO / "target"))
    fmus = {model: packaged_fmu(model) for model in MODELS}
    for model, fmu in fmus.items():
        shutil.copy(fmu, tmp_path / f"{model}.fmu")
    try:
        repackage(fmus["GearTrain"], env)
        for model, fmu in fmus.items():
            md = read_model_description(str(fmu))
            assert md.generationDateAndTime == "2024-02-29T23:59:59Z", model
            assert md.copyright.startswith("Copyright (c) 2024 "), model
            assert md.generationTool == f"{model} {md.version} (cargo xtask fmu)", model
    finally:
        for model, fmu in fmus.items():
            shutil.copy(tmp_path / f"{model}.fmu", fmu)


OUTPUTS = ["x_I", "F_I", "k_I", "T_flash_I", "x_rp1", "tau"]


def test_the_paper_case_file_gives_the_default_results(fmu_path):
    run = lambda start: simulate_fmu(
        str(fmu_path), fmi_type="CoSimulation", stop_time=0.005, output_interval=1e-4, start_values=start,
        output=OUTPUTS,
    )
    default = run({})
    from_file = run({"params_file": "paper_case.toml"})
    for name in OUTPUTS:
        assert np.array_equal(default[name], from_file[name]), name


def test_the_reference_result_is_reproduced_by_fmpy(fmu_path, archive):
    options = dict(line.split(",") for line in archive[f"{REFERENCE}/GearTrain_ref.opt"].decode().split())
    rows = list(csv.reader(io.StringIO(archive[f"{REFERENCE}/GearTrain_ref.csv"].decode())))
    names, reference = rows[0], np.array([[float(c) for c in r] for r in rows[1:]])
    step = float(options["StepSize"])
    result = simulate_fmu(
        str(fmu_path), fmi_type="CoSimulation", start_time=float(options["StartTime"]),
        stop_time=float(options["StopTime"]), output_interval=step, relative_tolerance=float(options["RelTol"]),
        output=names[1:],
    )
    every = round(float(options["OutputInterval"]) / step)
    assert_matches_recording(result[::every], names, reference)


def test_a_tunable_change_takes_effect_at_the_next_step(model_description, unzipdir, vr, messages):
    def run(change):
        fmu = FMU2Slave(guid=model_description.guid, unzipDirectory=str(unzipdir), modelIdentifier="GearTrain",
                        instanceName="tunable")
        fmu.instantiate(callbacks=messages.callbacks, loggingOn=True)
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        h, rows = 1e-4, []
        for k in range(20):
            if k == 10 and change:
                fmu.setReal([vr["damping_ratio"], vr["backlash.sp"]], [0.12, 3e-6])
            fmu.doStep(k * h, h)
            rows.append(fmu.getReal([vr["x_I"], vr["F_sp1"], vr["damping_ratio"]]))
        fmu.terminate()
        fmu.freeInstance()
        return np.array(rows)

    plain, tuned = run(False), run(True)
    assert np.array_equal(plain[:10], tuned[:10])
    assert not np.array_equal(plain[10], tuned[10]), "the step after the change differs"
    assert tuned[10:, 2].tolist() == [0.12] * 10
    events = [m for s, c, m in messages.lines if c == "logEvents"]
    assert any("t = 0.001 s: tunable parameters changed" in m and "damping_ratio = 0.12" in m for m in events), events


def test_a_missing_resources_folder_is_an_error_at_instantiation(fmu_path, model_description, tmp_path, messages):
    unzipped = Path(extract(str(fmu_path), unzipdir=str(tmp_path / "fmu")))
    shutil.rmtree(unzipped / "resources")
    fmu = FMU2Slave(guid=model_description.guid, unzipDirectory=str(unzipped), modelIdentifier="GearTrain",
                    instanceName="no-resources")
    with pytest.raises(Exception):
        fmu.instantiate(callbacks=messages.callbacks)
    assert "resources folder" in messages.last_error() and "does not exist" in messages.last_error(), messages.lines

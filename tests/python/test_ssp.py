"""The drive train's SSP parameter sets (examples/drivetrain/motor_gearbox_load/healthy.ssv, cracked.ssv, bound by
source from SystemStructure.ssd) and the masters that read SSP themselves (examples/drivetrain/ssp_masters.py):

* the SSD (as packed for either set) and both sets pass FMPy's schema validation (read_ssd(validate=True), which also
  validates every bound .ssv) and pyssp-standard's compliance check, and both checks refuse a broken file;
* libcosim (from_ssp_file), FMPy (simulate_ssp), Ecos and fmucontainer's container FMU (simulated by FMPy) run both
  archives; `coupling` and `crack.length` reach GearTrain (read back from the FMU by libcosim and Ecos; the crack's
  dip in the stage-I mesh stiffness k_I in every master), and the masters agree on the steady output speed to 1e-4
  relative and on the efficiency;
* the constructs the system files avoid, each with the master that needs the form they use instead."""

import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from conftest import REPO, packaged_fmu

pytest.importorskip("libcosimpy")
pytest.importorskip("ecospy")
sys.path.insert(0, str(REPO / "examples" / "drivetrain"))
import run  # noqa: E402
import ssp_masters  # noqa: E402

RATIO = (100 / 29) * (90 / 36) * (1 + 100 / 28)  # the kinematic ratio of Table 1's teeth
SPEED_AGREEMENT = 1e-4  # relative, between masters (issue 24)
# Efficiency P_out / P_in: the masters differ in their initialisation and in when they read the direct-feedthrough
# input_shaft.tau, and agree to far below this (measured 4e-7); the steady value is 0.95858
# (examples/drivetrain/README.md).
EFFICIENCY_AGREEMENT = 1e-4
# The crack lowers k_I while the cracked tooth meshes: the window's minimum drops by 4.1 % (2.5698e8 -> 2.4652e8 N/m,
# the same in every master, examples/drivetrain/ssp_masters.py); half of that is the bound.
CRACK_DIP = 0.98


@pytest.fixture(scope="module")
def archives(tmp_path_factory):
    """{parameter set: the .ssp run.py writes for it}."""
    for model in ["Motor", "GearTrain", "Load"]:
        packaged_fmu(model)
    out = tmp_path_factory.mktemp("ssp")
    return {name: run.write_ssp(out, name) for name in run.PARAMETER_SETS}


@pytest.fixture(scope="module")
def windows(archives, tmp_path_factory):
    """{(parameter set, master): steady window} of every master on both archives."""
    work = tmp_path_factory.mktemp("masters")
    return {(name, master): ssp_masters.run_master(master, ssp, work)
            for name, ssp in archives.items() for master in ssp_masters.MASTERS}


def test_each_archive_binds_its_own_set(archives):
    for name, ssp in archives.items():
        with zipfile.ZipFile(ssp) as z:
            assert set(z.namelist()) == {"SystemStructure.ssd", f"resources/{name}.ssv", "resources/Motor.fmu",
                                         "resources/GearTrain.fmu", "resources/Load.fmu"}
        assert ssp_masters.bound_set_name(ssp) == name
        values = {k: float(v) for k, (_, v) in ssp_masters.bound_parameters(ssp)["gearbox"].items()}
        assert values == {k: v for k, (_, v) in run.parameter_set(name).items()}
    assert run.parameter_set("healthy")["crack.length"][1] == 0
    assert run.parameter_set("cracked")["crack.length"][1] == run.CRACK > 0


def test_fmpy_schema_validation(archives, tmp_path):
    from fmpy.ssp.ssd import read_ssd

    for ssp in archives.values():
        read_ssd(str(ssp), validate=True)  # the SSD, and the bound .ssv through read_ssv(validate=True)
    broken = tmp_path / "broken.ssp"
    with zipfile.ZipFile(archives["healthy"]) as z, zipfile.ZipFile(broken, "w") as out:
        ssd = z.read("SystemStructure.ssd").decode().replace(' kind="output"', "", 1)
        out.writestr("SystemStructure.ssd", ssd)
    with pytest.raises(Exception, match="kind"):
        read_ssd(str(broken), validate=True)


def test_pyssp_standard_compliance(archives, tmp_path):
    from pyssp_standard.ssd import SSD
    from pyssp_standard.ssv import SSV

    files = []
    for name, ssp in archives.items():
        with zipfile.ZipFile(ssp) as z:
            for member in ["SystemStructure.ssd", f"resources/{name}.ssv"]:
                path = tmp_path / name / member
                path.parent.mkdir(parents=True, exist_ok=True)
                path.write_bytes(z.read(member))
                files.append(path)
    for path in files:
        with (SSD if path.suffix == ".ssd" else SSV)(path) as document:
            document.__check_compliance__()
    broken = tmp_path / "broken.ssv"
    broken.write_text(run.SYSTEM.joinpath("healthy.ssv").read_text().replace(' value="2"', ""))
    with pytest.raises(Exception, match="value"), SSV(broken) as document:
        document.__check_compliance__()


@pytest.mark.parametrize("master", ["libcosim", "ecos"])
def test_the_bound_set_reaches_the_fmu(windows, master):
    """Read back from GearTrain by the master after the run: coupling = 2 and the set's crack length."""
    for name in run.PARAMETER_SETS:
        assert windows[(name, master)]["read_back"] == {
            "coupling": 2, "crack.length": run.parameter_set(name)["crack.length"][1]}


@pytest.mark.parametrize("master", ssp_masters.MASTERS)
def test_the_crack_reaches_the_fmu(windows, master):
    healthy, cracked = (np.min(windows[(name, master)]["k_I"]) for name in run.PARAMETER_SETS)
    print(master, healthy, cracked)
    assert cracked < CRACK_DIP * healthy, (healthy, cracked)


@pytest.mark.parametrize("name", run.PARAMETER_SETS)
def test_masters_agree_on_the_steady_output(windows, name):
    """Every master on the speed_torque train at the motor's 40 Hz (coupling = 1 would freeze the output at
    4.8148 rad/s) at the kinematic ratio, and on libcosim's steady output speed to 1e-4 relative and efficiency."""
    figures = {m: ssp_masters.steady_figures(windows[(name, m)]) for m in ssp_masters.MASTERS}
    print(name, figures)
    speed, efficiency = figures["libcosim"]
    assert abs(speed * RATIO / run.W_SET - 1) < 1e-3, speed
    assert abs(efficiency - 0.9586) < 1e-3, efficiency
    for master, (s, e) in figures.items():
        assert abs(s / speed - 1) < SPEED_AGREEMENT, (master, s, speed)
        assert abs(e - efficiency) < EFFICIENCY_AGREEMENT, (master, e, efficiency)


# The forms the system files avoid, and the master that needs the one they use.


def _archive_with(tmp_path, ssd=None, ssv=None):
    """drivetrain.ssp (healthy) with SystemStructure.ssd and/or healthy.ssv replaced by the given texts."""
    path = tmp_path / "variant.ssp"
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("SystemStructure.ssd", ssd or run.ssd_for("healthy"))
        z.writestr("resources/healthy.ssv", ssv or run.SYSTEM.joinpath("healthy.ssv").read_text())
        for fmu, _ in run.read_ssd()[0].values():
            z.write(run.FMU_DIR / fmu, f"resources/{fmu}")
    return path


def _healthy_set_for_simulate_ssp(without=None):
    """healthy.ssv as simulate_ssp's parameter_set (names prefixed with the component), less the parameter `without`."""
    from fmpy.ssp.ssd import Parameter, ParameterSet

    bound = ParameterSet(name="healthy")
    for name, (kind, value) in run.parameter_set("healthy").items():
        if name != without:
            bound.parameters.append(Parameter(name=f"gearbox.{name}", type=kind, value=value))
    return bound


def test_ecos_applies_only_a_set_named_at_init(archives):
    """Ecos (0.7.2) keeps every parameter set, inline or by source, under its ssv:ParameterSet name and applies one
    only when init(parameter_set=...) names it: without the name GearTrain stays in coupling = 1 and no error is
    reported. So the sets are named after their case, and ssp_masters.run_ecos names the bound one."""
    from ecospy import EcosSimulation

    for parameter_set, coupling in [(None, 1), ("healthy", 2)]:
        simulation = EcosSimulation(step_size=run.STEP, ssp_path=str(archives["healthy"]))
        simulation.init(parameter_set=parameter_set)
        assert simulation.get_integer("gearbox::coupling") == coupling
        simulation.terminate()
        simulation.free()


def test_ecos_refuses_an_ssv_enumeration(tmp_path):
    """coupling is an ssv:Integer: Ecos refuses an ssv:Enumeration value (and libcosim sets no FMI 2.0 Enumeration
    variable, which is why the FMU's coupling is an Integer)."""
    from ecospy import EcosSimulation

    ssv = run.SYSTEM.joinpath("healthy.ssv").read_text()
    enumeration = ssv.replace('<ssv:Integer value="2"/>', '<ssv:Enumeration value="speed_torque"/>')
    assert enumeration != ssv
    with pytest.raises(Exception, match="Unknown XML node in ssv:Parameter"):
        EcosSimulation(step_size=run.STEP, ssp_path=str(_archive_with(tmp_path, ssv=enumeration)))


def test_libcosim_ignores_enumeration_variables(archives):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.ERROR)
    execution = CosimExecution.from_ssp_file(ssp_path=str(archives["healthy"]), step_size=round(run.STEP * run.NS))
    gearbox = {s.name.decode(): s.index for s in execution.slave_infos()}["gearbox"]
    names = {v.name.decode() for v in execution.slave_variables(gearbox)}
    assert "coupling" in names and "contact_I" not in names  # contact_I: an Enumeration output


def test_fmpy_simulate_ssp_needs_the_standstill_start_speed(tmp_path):
    """FMPy's simulate_ssp starts every connector at 0.0 and passes no output to an input before initialisation, so
    without w_in = 0 in the set GearTrain initialises its train at its own start value w_in = 251.3 rad/s, then meets
    the standing motor, and a step fails (between 1.0 and 1.5 s). The sets hold w_in = 0, the standstill the other
    masters pass from the motor anyway, and T_out = 0, which starts the meshes undeflected like the standing load
    (with its start value 265 N.m the run goes through, but the output flange jumps to 1.2 rad/s in the first
    step)."""
    from fmpy.ssp.simulation import simulate_ssp

    bound = _healthy_set_for_simulate_ssp(without="w_in")
    with pytest.raises(Exception, match="fmi2DoStep failed"):
        simulate_ssp(str(_archive_with(tmp_path)), stop_time=1.5, step_size=run.STEP, parameter_set=bound)


def test_fmpy_simulate_ssp_needs_every_input_connector_connected(tmp_path):
    """crack.length has no connector: FMPy's simulate_ssp feeds an unconnected input connector from the source of the
    connection found last (get_connections keeps the previous match), here the load torque, and GearTrain refuses
    its first negative value as a crack length. The bound set sets crack.length by its FMU name, as SSP allows."""
    from fmpy.ssp.simulation import simulate_ssp

    connector = '<ssd:Connector name="T_out" kind="input"><ssc:Real unit="N.m"/></ssd:Connector>'
    ssd = run.ssd_for("healthy")
    assert connector in ssd
    unconnected = '<ssd:Connector name="crack.length" kind="input"><ssc:Real/></ssd:Connector>'
    ssd = ssd.replace(connector, connector + unconnected)
    bound = _healthy_set_for_simulate_ssp()
    with pytest.raises(Exception, match="fmi2SetReal failed"):
        simulate_ssp(str(_archive_with(tmp_path, ssd=ssd)), stop_time=0.01, step_size=run.STEP, parameter_set=bound)


def test_fmucontainer_takes_no_parameter_binding(archives, tmp_path):
    """`fmucontainer -container drivetrain.ssp:1e-4` builds the container from the SSD's components and connections
    only: GearTrain stays in coupling = 1 (prescribed) and its first step refuses the motor's start speed, so
    ssp_masters.build_container gives the bound set to the container as start values."""
    shutil.copy(archives["healthy"], tmp_path)
    fmucontainer = shutil.which("fmucontainer") or str(Path(sys.executable).parent / "fmucontainer")
    done = subprocess.run([fmucontainer, "-container", f"drivetrain.ssp:{run.STEP}", "-fmu-directory", str(tmp_path)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    # in a process of its own: after the other FMUs of the session, FMPy's logger callback can fail to take the
    # container's forwarded messages ("TypeError: cannot build parameter") and the log would be lost
    script = (f"from fmpy import simulate_fmu; simulate_fmu({str(tmp_path / 'drivetrain.fmu')!r}, "
              f"stop_time=0.01, step_size={run.STEP!r})")
    sim = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    log = sim.stdout + sim.stderr
    assert sim.returncode != 0 and "fmi2DoStep failed" in log, log
    assert "in coupling = prescribed" in log, log

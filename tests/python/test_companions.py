"""Motor.fmu and Load.fmu, the companions of GearTrain built on the same FMI layer: FMPy's validator, the OSP model
description in the archive, the exported symbols, an FMPy co-simulation of the motor's run-up, and libcosim running
the motor coupled directly to the load through their OSP angular mechanical ports
(examples/drivetrain/motor_load/OspSystemStructure.xml)."""

import math
import shutil
import subprocess
import zipfile

import pytest
from conftest import REPO, packaged_fmu
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

COMPANIONS = ["Motor", "Load"]
W = 2 * math.pi * 40  # the motor's default set-point [rad/s]: motor 40 Hz


@pytest.mark.parametrize("model", COMPANIONS)
def test_validate_fmu_finds_no_problem(model):
    assert validate_fmu(str(packaged_fmu(model))) == []


@pytest.mark.parametrize("model", COMPANIONS)
def test_archive_carries_the_osp_description_and_only_fmi_symbols(model, tmp_path):
    with zipfile.ZipFile(packaged_fmu(model)) as z:
        names = set(z.namelist())
        assert f"{model}_OspModelDescription.xml" in names
        assert "AngularMechanicalPort" in z.read(f"{model}_OspModelDescription.xml").decode()
        so = tmp_path / f"{model}.so"
        so.write_bytes(z.read(f"binaries/linux64/{model}.so"))
    # libcosim looks for the OSP description beside the FMU.
    assert (packaged_fmu(model).parent / f"{model}_OspModelDescription.xml").exists()
    if shutil.which("nm") is None:
        pytest.skip("binutils nm is not installed")
    out = subprocess.run(["nm", "-D", "--defined-only", str(so)], check=True, capture_output=True, text=True)
    symbols = [line.split()[-1] for line in out.stdout.splitlines() if line.strip()]
    # The 34 FMI 2.0 functions and the 75 FMI 3.0 ones (the same library serves <model>-fmi3.fmu).
    assert len([s for s in symbols if s.startswith("fmi2")]) == 34, symbols
    assert len([s for s in symbols if s.startswith("fmi3")]) == 75, symbols
    assert len(symbols) == 34 + 75, symbols


def test_fmpy_runs_the_motor_up_to_its_set_point():
    # Unloaded rotor (J = 0.005 kg m²) behind the default PI loop; a 0.2 s run-up to W, held to 0.5 s.
    result = simulate_fmu(
        str(packaged_fmu("Motor")),
        fmi_type="CoSimulation",
        stop_time=0.5,
        output_interval=1e-3,
        start_values={"setpoint.run_up_duration": 0.2},
        output=["shaft.w", "setpoint.w", "airgap.tau", "current"],
    )
    assert result["time"][-1] == pytest.approx(0.5)
    assert result["setpoint.w"][-1] == pytest.approx(W, rel=1e-12)
    assert abs(result["shaft.w"][-1] - W) < 1e-6 * W
    # No load: in steady state the air-gap torque (and the current proxy, k_t = 1 N m/A) is ~0.
    assert abs(result["airgap.tau"][-1]) < 1e-6
    assert max(abs(result["airgap.tau"])) <= 20.0  # controller.torque_limit


def test_libcosim_runs_motor_and_load_to_the_set_point():
    libcosimpy = pytest.importorskip("libcosimpy")  # noqa: F841
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    packaged_fmu("Motor"), packaged_fmu("Load")
    log_output_level(CosimLogLevel.WARNING)
    config = REPO / "examples" / "drivetrain" / "motor_load" / "OspSystemStructure.xml"
    execution = CosimExecution.from_osp_config_file(osp_path=str(config))
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer=observer)
    index = {s.name.decode(): s.index for s in execution.slave_infos()}
    motor, load = index["motor"], index["load"]
    ref = {i: {v.name.decode(): v.reference for v in execution.slave_variables(i)} for i in (motor, load)}

    def motor_values(*names):
        return observer.last_real_values(motor, [ref[motor][n] for n in names])

    def load_values(*names):
        return observer.last_real_values(load, [ref[load][n] for n in names])

    # Half-way up the 1 s run-up, the bond carries the speed one way and the torque the other (one step apart).
    assert execution.simulate_until(target_time=500_000_000)
    w, tau = motor_values("shaft.w", "shaft.tau")
    assert 0.4 * W < w < 0.6 * W
    assert load_values("flange.w")[0] == pytest.approx(w, rel=1e-3)
    assert tau == pytest.approx(load_values("flange.tau")[0], rel=1e-3)
    # The load takes its law T0 + c w² plus the torque that accelerates J_load = 0.056 kg m² along the ramp
    # (W per second): 0.65 + 9.2613e-5 w² + 0.056 W ≈ 16.2 N m at w ≈ W/2.
    assert tau == pytest.approx(0.65 + 9.2613e-5 * w**2 + 0.056 * W, rel=0.05)
    # Steady operation: the PI loop (integral action) holds the set-point exactly, and the load takes
    # T0 + c W² = 0.65 + 9.2613e-5 · W² = 6.49994 N m (the OSP system structure's load).
    assert execution.simulate_until(target_time=2_000_000_000)
    w, airgap, reference = motor_values("shaft.w", "airgap.tau", "setpoint.w")
    assert reference == pytest.approx(W, rel=1e-12)
    assert abs(w - W) < 1e-6 * W
    expected = 0.65 + 9.2613e-5 * W**2
    assert load_values("flange.tau")[0] == pytest.approx(expected, rel=1e-6)
    assert airgap == pytest.approx(expected, rel=1e-6)
    assert load_values("load.w")[0] == pytest.approx(W, rel=1e-6)

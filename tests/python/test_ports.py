"""The drivetrain ports (MODEL.md section 14) through the real importers: the OSP-IS description is at the FMU root
and names existing variables; libcosim runs GearTrain in coupling = speed_torque with the flange inputs driven by an
override manipulator, and its trajectory equals FMPy's for the same input history, bit for bit; the output flange
turns at the kinematic ratio."""

import zipfile
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave

libcosimpy = pytest.importorskip("libcosimpy")
from libcosimpy.CosimEnums import CosimVariableType  # noqa: E402
from libcosimpy.CosimExecution import CosimExecution  # noqa: E402
from libcosimpy.CosimManipulator import CosimManipulator  # noqa: E402
from libcosimpy.CosimObserver import CosimObserver  # noqa: E402
from libcosimpy.CosimSlave import CosimLocalSlave  # noqa: E402

H = 1e-4  # [s]
N = 100  # steps
NS = 1_000_000_000
SPEED_TORQUE = 2
W_IN = 80 * np.pi  # [rad/s], the start speed (a jump of the held speed would ring the input-shaft mode)
T_OUT = 250.0  # [N m] (start value 265: the override acts)
RATIO = (100 / 29) * (90 / 36) * (1 + 100 / 28)
OBSERVED = ["input_shaft.tau", "output_shaft.w", "input_shaft.w"]


def test_osp_description_is_packaged_and_names_fmu_variables(fmu_path, model_description):
    with zipfile.ZipFile(fmu_path) as z:
        assert "GearTrain_OspModelDescription.xml" in z.namelist()
        root = ET.fromstring(z.read("GearTrain_OspModelDescription.xml"))
    ns = {"osp": "https://open-simulation-platform.com/OspModelDescription/1.0.0"}
    ports = root.findall(".//osp:AngularMechanicalPort", ns)
    assert [p.get("name") for p in ports] == ["input_flange", "output_flange"]
    names = {v.name: v for v in model_description.modelVariables}
    refs = [v.get("ref") for v in root.iter("{%s}Variable" % ns["osp"])]
    assert refs and all(r in names for r in refs), refs
    # Each port bonds one input with one output (speed_torque causality).
    for port in ports:
        causalities = sorted(names[v.get("ref")].causality for v in port.iter("{%s}Variable" % ns["osp"]))
        assert causalities == ["input", "output"], port.get("name")


def fmpy_trajectory(model_description, unzipdir, vr):
    fmu = FMU2Slave(
        guid=model_description.guid, unzipDirectory=str(unzipdir), modelIdentifier="GearTrain", instanceName="ref"
    )
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.setInteger([vr["coupling"]], [SPEED_TORQUE])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    rows = [fmu.getReal([vr[n] for n in OBSERVED])]
    step = round(H * NS)
    for k in range(N - 1):
        fmu.setReal([vr["w_in"], vr["T_out"]], [W_IN, T_OUT])
        t0, t1 = k * step / NS, (k + 1) * step / NS
        fmu.doStep(t0, t1 - t0)
        rows.append(fmu.getReal([vr[n] for n in OBSERVED]))
    fmu.terminate()
    fmu.freeInstance()
    return np.array(rows)


def test_libcosim_runs_speed_torque_with_driven_flanges(fmu_path, model_description, unzipdir, vr):
    execution = CosimExecution.from_step_size(step_size=round(H * NS))
    train = execution.add_local_slave(CosimLocalSlave(fmu_path=str(fmu_path), instance_name="gearbox"))
    assert execution.integer_initial_value(train, vr["coupling"], SPEED_TORQUE)
    override = CosimManipulator.create_override()
    assert execution.add_manipulator(manipulator=override)
    assert override.slave_real_values(train, [vr["w_in"], vr["T_out"]], [W_IN, T_OUT])
    observer = CosimObserver.create_time_series()
    assert execution.add_observer(observer=observer)
    for name in OBSERVED:
        observer.start_time_series(train, value_reference=vr[name], variable_type=CosimVariableType.REAL)
    assert execution.simulate_until(target_time=round(N * H * NS)), "libcosim ran the execution"
    columns = []
    for name in OBSERVED:
        _, _, values = observer.time_series_real_samples(
            train, value_reference=vr[name], from_step=0, sample_count=N + 1
        )
        assert len(values) == N
        columns.append(values)
    cosim = np.array(columns).T
    reference = fmpy_trajectory(model_description, unzipdir, vr)
    assert np.array_equal(cosim, reference)
    # The override really acted: the load change moves the reaction torque.
    assert cosim[-1, 0] != cosim[0, 0]
    tau_in, w_out, w_in = cosim[-1]
    # The input flange runs at the driven speed; the output at the kinematic ratio within the shaft vibration.
    assert w_in == W_IN
    assert abs(w_out * RATIO / W_IN - 1) < 0.05, w_out * RATIO / W_IN
    # The reaction torque carries the load referred to the input (plus losses and the speed change's inertia).
    assert tau_in > 0


# The library's efficiency of the coupled gearbox with everything on at 40 Hz and 265 N m, from the energy balance
# (model/tests/ports.rs `EFFICIENCY`, `cargo test -p geartrain --release --test ports -- --nocapture`).
LIBRARY_EFFICIENCY = 0.9585
# A master sees only the flanges: over a 1 s window the raw W_out / W_in differs from the energy-balance value by the
# stored energy the lightly damped input-shaft mode exchanges (±4 J of ≈ 1 760 J, MODEL.md section 14.6).
EFFICIENCY_TOLERANCE = 5e-3


def test_speed_torque_efficiency_equals_the_library(model_description, unzipdir, vr):
    """FMPy drives GearTrain in speed_torque at the rig's 40 Hz and 265 N m; the mean efficiency P_out / P_in at the
    flanges over 0.25–1.25 s lies in (0.9, 1) and equals the library's within EFFICIENCY_TOLERANCE."""
    fmu = FMU2Slave(
        guid=model_description.guid, unzipDirectory=str(unzipdir), modelIdentifier="GearTrain", instanceName="eta"
    )
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.setInteger([vr["coupling"]], [SPEED_TORQUE])
    fmu.setReal([vr["w_in"], vr["T_out"]], [W_IN, 265.0])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    names = ["input_shaft.tau", "input_shaft.w", "output_shaft.w"]
    start, stop = 0.25, 1.25
    rows = []
    for k in range(round(stop / H)):
        fmu.doStep(k * H, H)
        if (k + 1) * H > start + 1e-9:
            rows.append(fmu.getReal([vr[n] for n in names]))
    fmu.terminate()
    fmu.freeInstance()
    tau_in, w_in, w_out = np.array(rows).T
    efficiency = np.mean(265.0 * w_out) / np.mean(tau_in * w_in)
    print(f"FMU efficiency {efficiency:.6f} (library {LIBRARY_EFFICIENCY}); speed ratio {np.mean(w_in) / np.mean(w_out):.6f}")
    assert 0.9 < efficiency < 1.0
    assert abs(efficiency - LIBRARY_EFFICIENCY) < EFFICIENCY_TOLERANCE


def test_libcosim_cannot_set_an_enumeration_so_coupling_is_an_integer(fmu_path, model_description):
    """Why `coupling` is an Integer (MODEL.md section 14.1): libcosim 0.0.6 drops every Enumeration variable when it
    loads an FMU (friction_model is not in its variable list) and refuses it also as an integer value reference,
    as an initial value and through the override manipulator. If this starts to pass, coupling can become an
    Enumeration."""
    md = {v.name: v for v in model_description.modelVariables}
    assert md["friction_model"].type == "Enumeration" and md["coupling"].type == "Integer"
    execution = CosimExecution.from_step_size(step_size=round(H * NS))
    train = execution.add_local_slave(CosimLocalSlave(fmu_path=str(fmu_path), instance_name="gearbox"))
    listed = {v.name.decode() for v in execution.slave_variables(train)}
    assert "coupling" in listed and "friction_model" not in listed
    enum_vr = md["friction_model"].valueReference
    assert not execution.integer_initial_value(train, enum_vr, 2)
    override = CosimManipulator.create_override()
    assert execution.add_manipulator(manipulator=override)
    assert not override.slave_integer_values(train, [enum_vr], [2])
    assert execution.integer_initial_value(train, md["coupling"].valueReference, SPEED_TORQUE)

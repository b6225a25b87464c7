"""The Open Simulation Platform's libcosim (C++; loads FMUs through FMI Library, whose XML parser is stricter):
two GearTrain instances in one execution, stepped on worker threads, one of them with an override manipulator on
its inputs; both trajectories equal FMPy's for the same input history, bit for bit.

libcosim keeps time in integer nanoseconds and hands t = ns / 1e9 to fmi2DoStep; the override manipulator sets its
value before every step (not during initialisation). The FMPy reference does exactly the same."""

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
N = 50  # steps
NS = 1_000_000_000


def fmpy_trajectory(model_description, unzipdir, vr, omega, t_in_during_steps):
    """FMPy low-level run: Omega set before initialisation; T_in set to `t_in_during_steps` before every step.
    Returns x_I at t = 0, h, …, (N − 1) h, the samples libcosim's time-series observer keeps for N steps."""
    fmu = FMU2Slave(
        guid=model_description.guid, unzipDirectory=str(unzipdir), modelIdentifier="GearTrain", instanceName="ref"
    )
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.setReal([vr["Omega"]], [omega])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    x = [fmu.getReal([vr["x_I"]])[0]]
    step = round(H * NS)
    for k in range(N - 1):
        if t_in_during_steps is not None:
            fmu.setReal([vr["T_in"]], [t_in_during_steps])
        t0, t1 = k * step / NS, (k + 1) * step / NS
        fmu.doStep(t0, t1 - t0)
        x.append(fmu.getReal([vr["x_I"]])[0])
    fmu.terminate()
    fmu.freeInstance()
    return np.array(x)


def test_two_instances_with_an_override_match_fmpy(fmu_path, model_description, unzipdir, vr):
    execution = CosimExecution.from_step_size(step_size=round(H * NS))
    first = execution.add_local_slave(CosimLocalSlave(fmu_path=str(fmu_path), instance_name="train_a"))
    second = execution.add_local_slave(CosimLocalSlave(fmu_path=str(fmu_path), instance_name="train_b"))
    assert (first, second) == (0, 1)
    assert execution.real_initial_value(first, vr["Omega"], 0.8)
    assert execution.real_initial_value(second, vr["Omega"], 1.3)
    # The override holds T_in of the second train at 8 N m during every step.
    override = CosimManipulator.create_override()
    assert execution.add_manipulator(manipulator=override)
    assert override.slave_real_values(second, [vr["T_in"]], [8.0])
    observer = CosimObserver.create_time_series()
    assert execution.add_observer(observer=observer)
    for slave in (first, second):
        observer.start_time_series(slave, value_reference=vr["x_I"], variable_type=CosimVariableType.REAL)
    assert execution.simulate_until(target_time=round(N * H * NS)), "libcosim ran the execution"
    trajectories = {}
    for slave in (first, second):
        times, steps, values = observer.time_series_real_samples(
            slave, value_reference=vr["x_I"], from_step=0, sample_count=N + 1
        )
        # (N + 1 slots: libcosimpy trims one slot per step number 0 it sees, and step 0 is a real sample.)
        assert len(values) == N
        assert list(times) == [k * round(H * NS) for k in range(N)]
        trajectories[slave] = np.array(values)
    reference_a = fmpy_trajectory(model_description, unzipdir, vr, 0.8, None)
    reference_b = fmpy_trajectory(model_description, unzipdir, vr, 1.3, 8.0)
    assert np.array_equal(trajectories[first], reference_a)
    assert np.array_equal(trajectories[second], reference_b)
    # The override really acted: without it the second train would follow another trajectory.
    assert not np.allclose(reference_b, fmpy_trajectory(model_description, unzipdir, vr, 1.3, None), rtol=1e-6)

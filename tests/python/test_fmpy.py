"""The packaged FMU through FMPy: validation, co-simulation with inputs and start values on an exact output grid,
equality with the plain Rust simulator, debug logging, fmi2Discard, FMU state across processes, and bad input
rejected with a message."""

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import cargo_example
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

H = 1e-4  # communication step [s]
STOP = 0.02  # [s]
OUTPUTS = ["x_I", "F_I", "k_I", "x_II", "F_sp1", "x_rp1", "tau", "omega_e", "Omega_I", "Omega", "T_in"]


def test_validate_fmu_finds_no_problem(fmu_path):
    assert validate_fmu(str(fmu_path)) == []


def input_signal():
    """A ramp of Omega from 1.2 to 1.5 and a step of T_in from 6.5 to 8 N m at t = 0.01 s."""
    return np.array(
        [(0.0, 1.2, 6.5), (0.01, 1.35, 6.5), (0.01, 1.35, 8.0), (STOP, 1.5, 8.0)],
        dtype=[("time", np.float64), ("Omega", np.float64), ("T_in", np.float64)],
    )


@pytest.fixture(scope="module")
def cosim_run(fmu_path):
    calls = []
    result = simulate_fmu(
        str(fmu_path),
        fmi_type="CoSimulation",
        start_time=0.0,
        stop_time=STOP,
        output_interval=H,
        relative_tolerance=1e-6,
        start_values={"damping_ratio": 0.06, "T_out": 265.0},
        input=input_signal(),
        output=OUTPUTS,
        fmi_call_logger=calls.append,
    )
    return result, calls


def test_output_grid_is_exact(cosim_run):
    result, _ = cosim_run
    n = round(STOP / H) + 1
    assert len(result) == n
    # FMPy computes the communication points as start + k·h.
    assert np.array_equal(result["time"], np.array([k * H for k in range(n)]))


def test_inputs_and_start_values_reach_the_fmu(cosim_run):
    result, calls = cosim_run
    t = np.asarray(result["time"])
    # The value recorded at t_{k+1} is the input held over [t_k, t_{k+1}]; at the step time t = 0.01 s FMPy applies
    # the value after the step.
    held = np.asarray(result["Omega"])[1:]
    assert np.allclose(held, np.interp(t[:-1], [0, STOP], [1.2, 1.5]), rtol=0, atol=1e-12)
    t_in = np.asarray(result["T_in"])
    # (FMPy's linear interpolation between two equal values may round by one ulp.)
    assert np.allclose(t_in[:101], 6.5, rtol=0, atol=1e-12) and np.allclose(t_in[101:], 8.0, rtol=0, atol=1e-12)
    assert np.array_equal(np.asarray(result["Omega_I"])[1:], held)
    assert any("fmi2SetReal" in c and "0.06" in c for c in calls), "damping_ratio start value was set"


def test_call_sequence_is_the_fmi2_cs_order(cosim_run):
    _, calls = cosim_run
    names = [c.split("(")[0] for c in calls]
    first = lambda name: names.index(name)
    assert first("fmi2Instantiate") < first("fmi2SetupExperiment") < first("fmi2EnterInitializationMode")
    assert first("fmi2EnterInitializationMode") < first("fmi2ExitInitializationMode") < first("fmi2DoStep")
    assert names.count("fmi2DoStep") == round(STOP / H)
    assert names[-2:] == ["fmi2Terminate", "fmi2FreeInstance"]
    assert all("-> OK" in c or "fmi2FreeInstance" in c or "fmi2Instantiate" in c for c in calls), [
        c for c in calls if "-> OK" not in c
    ]


def test_results_equal_the_plain_rust_simulator(cosim_run, work_dir):
    """The same case through dynamics::Simulator directly (examples/fmu_reference.rs), with the inputs held over the
    same intervals, agrees within the integrator tolerance."""
    result, _ = cosim_run
    inputs = work_dir / "held_inputs.csv"
    with inputs.open("w") as f:
        f.write("t_start,Omega,T_in\n")
        for k in range(len(result) - 1):
            f.write(f"{float(result['time'][k])!r},{float(result['Omega'][k + 1])!r},{float(result['T_in'][k + 1])!r}\n")
    out = cargo_example("fmu_reference", "--inputs", str(inputs), "--stop", repr(STOP), "--damping-ratio", "0.06")
    lines = out.strip().splitlines()
    header = lines[0].split(",")
    reference = np.array([[float(x) for x in line.split(",")] for line in lines[1:]])
    assert reference.shape[0] == len(result)
    assert np.array_equal(reference[:, header.index("time")], result["time"])
    for name in ["x_I", "F_I", "x_II", "F_sp1", "x_rp1", "tau"]:
        ref = reference[:, header.index(name)]
        got = result[name]
        scale = np.max(np.abs(ref))
        # rtol 1e-6 of the integrator, on the scale of the signal.
        assert np.allclose(got, ref, rtol=1e-6, atol=1e-6 * scale), (name, np.max(np.abs(got - ref)) / scale)


def test_debug_logging_is_captured(fmu_path):
    lines = []
    signal = np.array(
        [(0.0, 0.0), (0.002, 0.0), (0.002, 1e-3), (0.004, 1e-3)],
        dtype=[("time", np.float64), ("crack.length", np.float64)],
    )
    simulate_fmu(
        str(fmu_path),
        fmi_type="CoSimulation",
        stop_time=0.004,
        output_interval=H,
        input=signal,
        debug_logging=True,
        logger=lambda env, name, status, category, message: lines.append((category.decode(), message.decode())),
    )
    events = [m for c, m in lines if c == "logEvents"]
    assert any("mesh tables built" in m for m in events), lines
    assert any("crack input changed to length = 0.001 m" in m and "mesh tables rebuilt" in m for m in events), lines


def test_discard_is_handled_with_last_successful_time(fmu_path):
    """One internal step per communication step cannot reach t + h: fmi2Discard; FMPy then asks fmi2Terminated and
    fmi2LastSuccessfulTime and stops there."""
    lines = []
    result = simulate_fmu(
        str(fmu_path),
        fmi_type="CoSimulation",
        stop_time=0.01,
        output_interval=1e-3,
        start_values={"solver.max_steps": 1},
        output=["x_I"],
        debug_logging=True,
        logger=lambda env, name, status, category, message: lines.append((status, message.decode())),
    )
    assert len(result) == 2
    last = result["time"][-1]
    assert 0.0 < last < 1e-3
    assert np.all(np.isfinite(result["x_I"]))
    discards = [m for s, m in lines if s == 2]
    assert any("discarded" in m and "last successful time" in m for m in discards), lines


SERIALIZE = r"""
import sys, json
from fmpy import read_model_description
from fmpy.fmi2 import FMU2Slave
unzipdir, blob_path, mode = sys.argv[1:4]
md = read_model_description(unzipdir)
vr = {v.name: v.valueReference for v in md.modelVariables}
fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier="GearTrain", instanceName=mode)
fmu.instantiate()
h = 1e-4
if mode == "first":
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setReal([vr["Omega"]], [0.9])
    fmu.exitInitializationMode()
    for k in range(20):
        fmu.doStep(k * h, h)
    state = fmu.getFMUstate()
    open(blob_path, "wb").write(fmu.serializeFMUstate(state))
    fmu.freeFMUstate(state)
else:
    fmu.setFMUstate(fmu.deSerializeFMUstate(open(blob_path, "rb").read()))
rows = []
for k in range(20, 40):
    fmu.doStep(k * h, h)
    rows.append([v.hex() for v in fmu.getReal([vr["x_I"], vr["F_I"], vr["x_rp3"], vr["tau"]])])
fmu.terminate()
fmu.freeInstance()
print(json.dumps(rows))
"""


def test_state_serialized_in_one_process_continues_in_another(unzipdir, work_dir):
    blob = work_dir / "state.bin"
    run = lambda mode: subprocess.run(
        [sys.executable, "-c", SERIALIZE, str(unzipdir), str(blob), mode], check=True, capture_output=True, text=True
    ).stdout
    first = run("first")
    assert blob.stat().st_size > 0
    second = run("second")
    # Bit for bit (the values are compared as hex floats).
    assert first == second


def test_parameter_file_from_percent_encoded_resources(slave, unzipdir, vr):
    (unzipdir / "resources" / "damping 5%.toml").write_text("[operating]\ndamping_ratio = 0.035\n")
    slave.setString([vr["params_file"]], ["damping 5%.toml"])
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    # The getter reports the value the model runs with: the file's.
    assert slave.getReal([vr["damping_ratio"]]) == [0.035]
    slave.doStep(0.0, H)


def initialized(slave):
    slave.setupExperiment(startTime=0.0, stopTime=0.01)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    return slave


def rejected(messages, call, expected):
    with pytest.raises(FMICallException) as error:
        call()
    assert error.value.status == 3
    assert expected in messages.last_error(), messages.lines


@pytest.mark.parametrize("name", ["T_in", "T_out", "Omega", "w_in", "crack.length", "crack.angle"])
@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_inputs_are_rejected(slave, messages, vr, name, bad):
    initialized(slave)
    rust = {"nan": "NaN", "inf": "inf", "-inf": "-inf"}[repr(bad)]
    rejected(messages, lambda: slave.setReal([vr[name]], [bad]), f"{name} = {rust} is not a finite number")
    slave.doStep(0.0, H)  # the instance is still usable


def test_negative_omega_is_rejected(slave, messages, vr):
    initialized(slave)
    rejected(messages, lambda: slave.setReal([vr["Omega"]], [-0.1]), "Omega = -0.1 is outside the allowed range [0, 10]")


def test_crack_past_the_centre_line_is_rejected(slave, messages, vr):
    initialized(slave)
    slave.doStep(0.0, H)
    # MODEL.md §4.3: at ν = 70° the crack reaches the centre line at q = 1.5 mm.
    slave.setReal([vr["crack.length"]], [1.6e-3])
    rejected(messages, lambda: slave.doStep(H, H), "reaches past the tooth centre line")
    assert "crack.length" in messages.last_error()


def test_negative_step_size_is_rejected(slave, messages):
    initialized(slave)
    rejected(messages, lambda: slave.doStep(0.0, -H), "communicationStepSize = -1.0000000000000000e-4 must be > 0")


def test_mismatched_communication_point_is_rejected(slave, messages):
    initialized(slave)
    slave.doStep(0.0, H)
    rejected(messages, lambda: slave.doStep(3 * H, H), "currentCommunicationPoint = 3.0000000000000003e-4 does not match")


def test_step_past_stop_time_is_rejected(slave, messages):
    initialized(slave)
    rejected(messages, lambda: slave.doStep(0.0, 0.02), "passes stopTime")


def test_setting_an_output_is_rejected(slave, messages, vr):
    initialized(slave)
    rejected(messages, lambda: slave.setReal([vr["F_I"]], [1.0]), '"F_I" is an output and cannot be set')


def test_setting_a_fixed_parameter_after_initialization_is_rejected(slave, messages, vr):
    initialized(slave)
    rejected(
        messages,
        lambda: slave.setInteger([vr["friction_model"]], [2]),
        'fixed parameter "friction_model" cannot be set after initialization',
    )


def test_wrong_call_order_is_rejected(slave, messages):
    rejected(messages, lambda: slave.doStep(0.0, H), "fmi2DoStep: Illegal call sequence (state = Instantiated)")


def test_variable_step_sizes(slave, vr):
    initialized(slave)
    t = 0.0
    for h in [1e-4, 3e-4, 2.5e-5, 1e-3]:
        slave.doStep(t, h)
        t += h
    tau, omega_e = slave.getReal([vr["tau"], vr["omega_e"]])
    assert tau == pytest.approx(omega_e * t, rel=1e-12)

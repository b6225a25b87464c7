"""Extreme but legal scenarios through FMPy's low-level FMU2Slave, stepped as a master steps: an Omega ramp over the
whole input range, a reversal of the input torque, a crack growing to its largest admissible length during the run,
integrator tolerances from 1e-12 to 1e-2 and communication steps from 1e-7 s to 1 s; in the coupled modes
(MODEL.md section 14) a speed ramp from standstill (speed_torque), an input torque step (torque_torque) and
communication steps up to and beyond the port-shaft limit (both modes).

Each scenario must run without a crash; a step may return fmi2Discard only with a reason in the log and the last
good state kept (finite outputs at fmi2LastSuccessfulTime), and the positions and velocities must be continuous
across every input change: a step of 1e-9 s after the change moves them by no more than the motion of such a step.
`pytest -s` prints the scenario → outcome table."""

import math
import re

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2LastSuccessfulTime

STATES = ["x_I", "x_II", "x_sp1", "x_rp1", "xdot_I", "xdot_II", "xdot_sp1", "xdot_rp1"]
OUTPUTS = STATES + ["F_I", "F_sp1", "k_I", "tau"]
OUTCOMES = []


class Run:
    """One instance stepped at fixed communication steps; records the outputs after every step."""

    def __init__(
        self, model_description, unzipdir, messages, start_values=None, tolerance=None, stop=None, coupling=None
    ):
        self.vr = {v.name: v.valueReference for v in model_description.modelVariables}
        self.messages = messages
        self.fmu = FMU2Slave(
            guid=model_description.guid,
            unzipDirectory=str(unzipdir),
            modelIdentifier=model_description.coSimulation.modelIdentifier,
            instanceName="extreme",
        )
        self.fmu.instantiate(callbacks=messages.callbacks, loggingOn=True)
        self.fmu.setupExperiment(tolerance=tolerance, startTime=0.0, stopTime=stop)
        if coupling is not None:
            self.fmu.setInteger([self.vr["coupling"]], [coupling])
        self.fmu.enterInitializationMode()
        for name, value in (start_values or {}).items():
            self.fmu.setReal([self.vr[name]], [value])
        self.fmu.exitInitializationMode()
        self.t = 0.0
        self.rows = [self.outputs()]
        self.discard = None

    def outputs(self):
        return np.array(self.fmu.getReal([self.vr[n] for n in OUTPUTS]))

    def real(self, name):
        return self.fmu.getReal([self.vr[name]])[0]

    def set(self, **inputs):
        for name, value in inputs.items():
            self.fmu.setReal([self.vr[name.replace("__", ".")]], [value])

    def step(self, h):
        """One communication step; False after a discard (the reason and the last good state are checked)."""
        try:
            status = self.fmu.fmi2DoStep(self.fmu.component, self.t, h, 1)
        except FMICallException as e:  # FMPy raises for every status above fmi2Warning
            status = e.status
        if status == 0:
            self.t += h
            self.rows.append(self.outputs())
            return True
        assert status == 2, f"fmi2DoStep({self.t}, {h}) returned {status}: {self.messages.last_error()}"
        last = self.fmu.getRealStatus(fmi2LastSuccessfulTime)
        reasons = [m for s, _, m in self.messages.lines if s == 2 and "discarded" in m]
        assert reasons, "a discard is explained in the log"
        assert self.t <= last <= self.t + h
        state = self.outputs()
        assert np.all(np.isfinite(state)), "the last good state is kept"
        self.discard = (last, reasons[-1])
        return False

    def continuous_change(self, **inputs):
        """Set inputs at the current communication point; the states 1e-12 s later equal those before within the
        motion of such a step: positions within velocity × 1e-12 s (×10) and velocities within 1e-4 relative (an
        acceleration of 10^8 relative per second; a wrong rescaling of the velocities at a table rebuild would be
        off by the ratio of the two ω_e), plus a round-off floor."""
        before = self.outputs()
        self.set(**inputs)
        dt = 1e-12
        assert self.step(dt), self.messages.last_error()
        after = self.rows[-1]
        n = len(STATES) // 2
        for i, name in enumerate(STATES):
            scale = max(abs(before[i]), 1e-12)
            allowed = 1e-6 * scale + (abs(before[i + n]) * dt * 10 if i < n else 1e-4 * scale)
            assert abs(after[i] - before[i]) <= allowed, (
                f"{name} jumps from {before[i]!r} to {after[i]!r} across the change {inputs}"
            )

    def finish(self, scenario):
        assert np.all(np.isfinite(np.array(self.rows)))
        outcome = (
            f"fmi2Discard at t = {self.discard[0]:.6g} s: {self.discard[1]}"
            if self.discard
            else f"OK: {len(self.rows) - 1} steps to t = {self.t:.6g} s, outputs finite"
        )
        OUTCOMES.append((scenario, outcome))
        self.fmu.terminate()
        self.fmu.freeInstance()
        return outcome


@pytest.fixture
def run(model_description, unzipdir, messages):
    return lambda **kw: Run(model_description, unzipdir, messages, **kw)


def test_omega_ramp_over_the_whole_range(run, model_description):
    omega_max = next(v.max for v in model_description.modelVariables if v.name == "Omega")
    r = run(start_values={"Omega": 0.0})
    n, h = 400, 5e-5
    for k in range(1, n + 1):
        omega = float(omega_max) * k / n
        if k % 100 == 0:
            r.continuous_change(Omega=omega)
        else:
            r.set(Omega=omega)
        if not r.step(h):
            break
    outcome = r.finish(f"Omega ramp 0 -> {omega_max} over {n} steps of {h} s")
    assert outcome.startswith("OK"), outcome


def test_input_torque_sign_reversal(run):
    r = run(start_values={"Omega": 1.0, "T_in": 6.5})
    h = 1e-4
    for k in range(100):
        assert r.step(h)
    r.continuous_change(T_in=-6.5)
    for k in range(100):
        assert r.step(h), r.messages.last_error()
    # A ramp back through zero.
    for k in range(1, 101):
        r.set(T_in=-6.5 + 13.0 * k / 100)
        assert r.step(h), r.messages.last_error()
    r.finish("T_in step 6.5 -> -6.5 N m, then ramp -6.5 -> 6.5 N m")


def largest_crack(model_description, unzipdir, messages):
    """q_max of the crack angle in use, from the FMU's own message for a crack past the centre line."""
    r = Run(model_description, unzipdir, messages)
    r.set(crack__length=0.01)
    with pytest.raises(FMICallException) as error:
        r.fmu.doStep(0.0, 1e-5)
    assert error.value.status == 3
    message = r.messages.last_error()
    r.fmu.freeInstance()
    return float(re.search(r"q_max = .* = ([0-9.eE+-]+) m", message).group(1))


def test_crack_grows_to_its_largest_length_during_the_run(run, model_description, unzipdir, messages):
    q_max = largest_crack(model_description, unzipdir, messages)
    messages.lines.clear()
    r = run(start_values={"Omega": 1.0})
    h = 1e-4
    for k in range(1, 11):
        for _ in range(10):
            assert r.step(h), r.messages.last_error()
        r.continuous_change(crack__length=q_max * k / 10)
    for _ in range(20):
        assert r.step(h), r.messages.last_error()
    rebuilt = [m for _, _, m in messages.lines if "mesh tables rebuilt" in m]
    assert len(rebuilt) == 10, rebuilt
    r.finish(f"crack 0 -> q_max = {q_max:.6g} m in 10 stages")


def test_tolerances_from_1e_12_to_1e_2(run):
    results = {}
    for rtol in [1e-12, 1e-9, 1e-6, 1e-4, 1e-2]:
        r = run(start_values={"Omega": 1.2}, tolerance=rtol)
        ok = all(r.step(1e-4) for _ in range(50))
        results[rtol] = r.rows[-1]
        r.finish(f"rtol = {rtol:g}, 50 steps of 1e-4 s")
        assert ok, r.discard
    reference = results[1e-12]
    errors = {rtol: abs(results[rtol][0] - reference[0]) / abs(reference[0]) for rtol in results}
    # Tighter tolerances land closer to the 1e-12 run.
    assert errors[1e-9] <= errors[1e-6] <= errors[1e-2] and errors[1e-6] < 1e-4, errors
    OUTCOMES.append(("rtol: relative error of x_I at 5 ms vs rtol 1e-12", ", ".join(f"{k:g}: {v:.2e}" for k, v in errors.items())))


@pytest.mark.parametrize("h,steps", [(1e-7, 200), (1e-5, 100), (1e-3, 10), (1.0, 1)])
def test_communication_steps_from_1e_7_to_1_s(run, h, steps):
    r = run(start_values={"Omega": 1.0})
    for _ in range(steps):
        if not r.step(h):
            break
    outcome = r.finish(f"communication step {h:g} s x {steps}")
    assert r.discard is None, outcome


SPEED_TORQUE, TORQUE_TORQUE = 2, 3
W_RIG = 80 * math.pi  # [rad/s], the rig's 40 Hz
KINEMATIC = (100 / 29) * (90 / 36) * (1 + 100 / 28)


def test_speed_torque_ramp_from_standstill(run):
    """speed_torque: w_in ramps 0 -> 40 Hz over 0.2 s (the start of a run-up, much faster than the rig's 2 s); the
    train follows: over the next 60 ms (one period of the train on the input shaft, which the ramp's end sets
    ringing with about 0.1 rad of twist) the output turns at the kinematic ratio within 2 %."""
    r = run(start_values={"w_in": 0.0}, coupling=SPEED_TORQUE)
    n, h = 2000, 1e-4
    for k in range(1, n + 1):
        w = W_RIG * k / n
        if k % 500 == 0:
            r.continuous_change(w_in=w)
        else:
            r.set(w_in=w)
        assert r.step(h), r.messages.last_error()
    start = [r.real("input_shaft.phi"), r.real("output_shaft.phi")]
    for _ in range(600):
        assert r.step(h), r.messages.last_error()
    ratio = (r.real("input_shaft.phi") - start[0]) / (r.real("output_shaft.phi") - start[1])
    outcome = r.finish(f"speed_torque: w_in ramp 0 -> {W_RIG:.2f} rad/s over {n} steps of {h} s; w_in/w_out {ratio:.3f}")
    assert abs(ratio / KINEMATIC - 1) < 0.02, outcome


def test_torque_torque_input_torque_step(run):
    """torque_torque at 40 Hz and T_out = 265 N m: T_in steps from 7 to 10 N m. The train speeds up at about
    (T_in - T_out / (i eta)) / J_in, J_in = 0.069 kg m^2 (the train referred to the input); over 0.05 s within a
    factor 2 of that (the input-shaft mode rings on top)."""
    r = run(start_values={"w_in": W_RIG, "T_in": 7.0, "T_out": 265.0}, coupling=TORQUE_TORQUE)
    h = 1e-4
    for _ in range(100):
        assert r.step(h), r.messages.last_error()
    w0 = r.real("input_shaft.w")
    r.continuous_change(T_in=10.0)
    for _ in range(500):
        assert r.step(h), r.messages.last_error()
    gain = r.real("input_shaft.w") - w0
    expected = (10.0 - 265.0 / (KINEMATIC * 0.9585)) / 0.069 * 0.05
    outcome = r.finish(f"torque_torque: T_in step 7 -> 10 N m; speed gain {gain:.3f} rad/s in 0.05 s (~{expected:.3f})")
    assert 0.5 * expected < gain < 2 * expected, outcome


@pytest.mark.parametrize("coupling", [SPEED_TORQUE, TORQUE_TORQUE])
def test_coupled_modes_take_steps_up_to_the_port_limit(run, coupling):
    """Communication steps of 5 ms (just inside the port-shaft limit of 5.3 ms, MODEL.md section 14.7) run; 10 ms
    is discarded with the reason and the last good state kept."""
    r = run(start_values={"w_in": W_RIG, "T_in": 6.9, "T_out": 265.0}, coupling=coupling)
    for _ in range(20):
        assert r.step(5e-3), r.messages.last_error()
    assert not r.step(1e-2)
    mode = {SPEED_TORQUE: "speed_torque", TORQUE_TORQUE: "torque_torque"}[coupling]
    outcome = r.finish(f"{mode}: 20 steps of 5 ms, then one of 10 ms")
    assert "communication step" in r.discard[1] and "port-shaft mode" in r.discard[1], outcome


def test_zz_print_outcomes():
    """The scenario → outcome table (runs last in this module)."""
    print("\n| scenario | outcome |\n|---|---|")
    for scenario, outcome in OUTCOMES:
        print(f"| {scenario} | {outcome} |")
    assert OUTCOMES

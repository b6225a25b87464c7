"""Input derivatives, the energy balance and the oil temperature of GearTrain.fmu through FMPy (model documentation
sections 14.10 to 14.12): simulate_fmu(set_input_derivatives=True) is accepted on a w_in ramp and, at a 1e-3 s step, lands closer to a
1e-5 s reference than the same run with the inputs held; in speed_torque and torque_torque the step-averaged outputs
close P_in - P_out - P_loss - dE_stored/dt over a steady window."""

import fmpy.simulation
import numpy as np
import pytest
from fmpy import simulate_fmu

SPEED_TORQUE, TORQUE_TORQUE = 2, 3
W0 = 80 * np.pi  # [rad/s], the rig's 40 Hz start speed
STOP = 0.04  # [s]
RAMP = 400.0  # [rad/s^2]: w_in from W0 to W0 + 16 rad/s over the run


@pytest.fixture
def input_derivative_arrays_sized(monkeypatch):
    """FMPy 0.3.32's Input allocates the derivative array of each input type with 9 elements
    (`derivatives=(value_type * 9)()` in fmpy/simulation.py), so `derivatives[:] = d` fails ("Can only assign sequence
    of same size") unless exactly 9 continuous inputs are given. Size it to the inputs, as the values array is."""
    original = fmpy.simulation.Input.__init__

    def sized(self, *args, **kwargs):
        original(self, *args, **kwargs)
        self.continuous = [
            c._replace(derivatives=(c.derivatives._type_ * len(c.vrs))()) for c in self.continuous
        ]

    monkeypatch.setattr(fmpy.simulation.Input, "__init__", sized)


def ramp_run(fmu_path, step, derivatives, calls=None):
    t = np.array([0.0, STOP])
    signal = np.array(list(zip(t, W0 + RAMP * t)), dtype=[("time", float), ("w_in", float)])
    return simulate_fmu(
        str(fmu_path),
        start_time=0.0,
        stop_time=STOP,
        output_interval=step,
        start_values={"coupling": SPEED_TORQUE},
        input=signal,
        output=["input_shaft.w", "input_shaft.tau", "output_shaft.w"],
        set_input_derivatives=derivatives,
        fmi_call_logger=calls.append if calls is not None else None,
    )


def test_a_speed_ramp_with_input_derivatives_is_closer_to_the_reference(fmu_path, input_derivative_arrays_sized):
    calls = []
    with_derivatives = ramp_run(fmu_path, 1e-3, True, calls)
    accepted = [c for c in calls if c.startswith("fmi2SetRealInputDerivatives")]
    assert accepted and all(c.endswith("-> OK") for c in accepted), calls[:20]
    held = ramp_run(fmu_path, 1e-3, False)
    reference = ramp_run(fmu_path, 1e-5, True)
    errors = {}
    for name in ["input_shaft.tau", "output_shaft.w"]:
        ref = np.interp(held["time"], reference["time"], reference[name])
        errors[name] = (
            np.sqrt(np.mean((with_derivatives[name] - ref) ** 2)),
            np.sqrt(np.mean((held[name] - ref) ** 2)),
        )
    print("RMS error against the 1e-5 s reference (with derivatives, held):", errors)
    for name, (ramped, zero_order) in errors.items():
        assert ramped < zero_order, (name, ramped, zero_order)
    # The input flange speed is the ramp at every communication point after the first step (FMPy passes a zero
    # derivative for the step from the start time: its first fmi2SetRealInputDerivatives has value 0).
    t = with_derivatives["time"]
    assert np.allclose(with_derivatives["input_shaft.w"][2:], W0 + RAMP * t[2:], rtol=1e-12)


@pytest.mark.parametrize("coupling", [SPEED_TORQUE, TORQUE_TORQUE])
def test_the_step_averaged_energy_balance_closes(fmu_path, coupling):
    """Friction, mesh damping and the shaft dampers on; the transmission error off, whose work the lumped model does
    not take from the rotation (section 14.10: with the default 2 um it leaves about 2 W, 2.6e-2 of the losses)."""
    h, stop, window_start = 1e-4, 0.3, 0.1
    no_te = {f"te_amplitude.{m}": 0.0 for m in ["I", "II", "sp", "rp"]}
    result = simulate_fmu(
        str(fmu_path),
        start_time=0.0,
        stop_time=stop,
        output_interval=h,
        start_values={"coupling": coupling, "T_in": 265.0 / 39.40887, **no_te},
        output=["P_in", "P_out", "P_loss", "Q_flow", "E_stored", "efficiency"],
    )
    t = result["time"]
    window = t > window_start + 0.5 * h  # the rows whose step lies inside the window
    w_in, w_out, w_loss = (h * np.sum(result[n][window]) for n in ["P_in", "P_out", "P_loss"])
    e0 = result["E_stored"][np.argmin(np.abs(t - window_start))]
    delta_e = result["E_stored"][-1] - e0
    residual = w_in - w_out - w_loss - delta_e
    eta = w_out / (w_in - delta_e)
    print(
        f"coupling {coupling}: W_in {w_in:.6f} J, W_out {w_out:.6f} J, W_loss {w_loss:.6f} J, dE {delta_e:.6f} J, "
        f"residual {residual:.3e} J ({residual / w_loss:.2e} of W_loss), efficiency {eta:.5f}"
    )
    assert w_loss > 0.0
    assert np.array_equal(result["Q_flow"], result["P_loss"])
    # What remains is the work of the time-varying mesh stiffness (section 14.10), about 1e-4 of the losses.
    assert abs(residual) < 1e-3 * w_loss, residual
    assert 0.9 < eta < 1.0
    assert np.all(np.isfinite(result["efficiency"]))


def test_an_oil_temperature_step_moves_friction_and_contact_temperature(fmu_path):
    """T_oil up by 20 K: the oil thins (Walther law), so the Benedict-Kelley friction coefficient rises (it grows as
    the viscosity falls), and the contact temperature rises with the bulk temperature and the larger flash."""
    step_time, stop = 0.02, 0.04
    signal = np.array([(0.0, 373.15), (step_time, 373.15), (step_time, 393.15), (stop, 393.15)],
                      dtype=[("time", float), ("T_oil", float)])
    result = simulate_fmu(
        str(fmu_path),
        start_time=0.0,
        stop_time=stop,
        output_interval=1e-4,
        start_values={"coupling": SPEED_TORQUE},
        input=signal,
        output=["mu_I", "T_contact_I"],
    )
    t = result["time"]
    before, after = (t > 0.01) & (t <= step_time), t > step_time + 0.005
    for name in ["mu_I", "T_contact_I"]:
        print(name, result[name][before].mean(), result[name][after].mean())
    assert result["mu_I"][after].mean() > result["mu_I"][before].mean()
    assert result["T_contact_I"][after].mean() > result["T_contact_I"][before].mean() + 20.0

"""Run the paper case through the packaged FMU with FMPy and draw its plots.

    cargo xtask fmu
    python3 -m venv .venv && .venv/bin/pip install -r examples/requirements.txt
    .venv/bin/python examples/run_fmu.py [--omega 1.2] [--crack-length 0.001] [--periods 800] [--out results/fmu]

The FMU runs 0 … N·T with T = 2π/(Ω ω_e) the stage-I mesh period, sampled 32 times per period (MODEL.md §5: the
first half is discarded as the transient). Writes `<out>/fmu_result.csv` and `<out>/fmu_response.png` with four
panels: the dimensionless dynamic transmission error u_I over the last 20 periods, the stage-I mesh force and
stiffness, the phase portrait (x_I, ẋ_I) of the retained half with its Poincaré points at t = nT, and the
amplitude spectrum of u_I over the retained half against f / f_I.
"""

import argparse
import math
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]


def reference_frequency(fmu_path, start_values):
    """ω_e [rad/s] of the tables of this case (it depends on the crack and the flash switch)."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(fmu_path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipdir = extract(str(fmu_path))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier="GearTrain", instanceName="probe")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    for name, value in start_values.items():
        fmu.setReal([vr[name]], [value])
    omega_e = fmu.getReal([vr["omega_e"]])[0]
    fmu.freeInstance()
    return omega_e


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--fmu", default=str(REPO / "target" / "fmu" / "GearTrain.fmu"))
    parser.add_argument("--omega", type=float, default=1.2, help="dimensionless excitation frequency Omega_I")
    parser.add_argument("--crack-length", type=float, default=0.0, help="crack length on one I1 tooth [m]")
    parser.add_argument("--periods", type=int, default=800, help="stage-I mesh periods to simulate")
    parser.add_argument("--samples-per-period", type=int, default=32)
    parser.add_argument("--out", default=str(REPO / "results" / "fmu"))
    args = parser.parse_args(argv)

    from fmpy import simulate_fmu

    fmu = Path(args.fmu)
    if not fmu.exists():
        sys.exit(f"{fmu} does not exist: run `cargo xtask fmu` first")
    start_values = {"Omega": args.omega, "crack.length": args.crack_length}
    omega_e = reference_frequency(fmu, start_values)
    period = 2 * math.pi / (args.omega * omega_e)  # stage-I mesh period T [s]
    h = period / args.samples_per_period
    stop = args.periods * period
    outputs = ["dte_I", "x_I", "xdot_I", "F_I", "k_I", "mu_I", "T_contact_I", "contact_I", "F_sp1", "omega_e"]
    print(f"omega_e = {omega_e:.3f} rad/s, T = {period * 1e3:.4f} ms, {args.periods} periods = {stop:.4f} s, h = {h:.3e} s")
    result = simulate_fmu(
        str(fmu),
        fmi_type="CoSimulation",
        stop_time=stop,
        output_interval=h,
        relative_tolerance=1e-6,
        start_values=start_values,
        output=outputs,
    )

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    csv = out / "fmu_result.csv"
    np.savetxt(csv, np.column_stack([result[n] for n in result.dtype.names]), delimiter=",",
               header=",".join(result.dtype.names), comments="")
    print(f"wrote {csv} ({len(result)} rows)")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = result["time"]
    keep = t >= stop / 2
    fig, ax = plt.subplots(2, 2, figsize=(12, 8))
    last = t >= stop - 20 * period
    ax[0, 0].plot(t[last] / period, result["dte_I"][last])
    ax[0, 0].set(xlabel="t / T", ylabel="u_I = x_I / p", title=f"Dynamic transmission error, Omega = {args.omega}")
    ax[0, 1].plot(t[last] / period, result["F_I"][last], label="F_I [N]")
    ax2 = ax[0, 1].twinx()
    ax2.plot(t[last] / period, result["k_I"][last] / 1e6, color="tab:orange", label="k_I [N/um]")
    ax[0, 1].set(xlabel="t / T", ylabel="F_I [N]", title="Stage I mesh force and stiffness")
    ax2.set_ylabel("k_I [N/um]")
    ax[1, 0].plot(result["x_I"][keep] * 1e6, result["xdot_I"][keep], lw=0.3)
    every = args.samples_per_period
    first = int(np.argmax(keep))
    ax[1, 0].plot(result["x_I"][first::every] * 1e6, result["xdot_I"][first::every], "r.", ms=3, label="t = nT")
    ax[1, 0].set(xlabel="x_I [um]", ylabel="dx_I/dt [m/s]", title="Phase portrait (retained half)")
    ax[1, 0].legend()
    u = result["dte_I"][keep]
    spectrum = np.abs(np.fft.rfft((u - u.mean()) * np.hanning(len(u)))) * 2 / len(u)
    f = np.fft.rfftfreq(len(u), d=h) * period  # in units of f_I = 1/T
    ax[1, 1].plot(f, spectrum / spectrum.max())
    ax[1, 1].set(xlim=(0, 2.5), xlabel="f / f_I", ylabel="normalised amplitude", title="Spectrum of u_I")
    fig.tight_layout()
    png = out / "fmu_response.png"
    fig.savefig(png, dpi=120)
    print(f"wrote {png}")


if __name__ == "__main__":
    main()

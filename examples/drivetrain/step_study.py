"""Communication-step study of Motor.fmu -> GearTrain.fmu (speed_torque) -> Load.fmu, the cracked rig
(crack.length = 1 mm, run-up to motor 40 Hz in 2 s, steady to 6 s; the last second, 3 s after the run-up, is
analysed: the drive's 16 Hz mode has decayed 60x below the f_d line there, README): three masters at
the steps 1e-4 ... 5e-3 s against the reference at 1e-5 s.

    cargo xtask fmu --platform linux64 && scripts/python-env.sh --examples
    .venv/bin/python examples/drivetrain/step_study.py [--out results/drivetrain/step_study] [--steps 1e-4,1e-3]

Masters:
* `zoh`: libcosim's fixed-step algorithm (Jacobi exchange, inputs held over the step), motor_gearbox_load/;
* `fmpy_deriv`: the FMPy master of run.py with first-order extrapolation: every input ramps over the step from the
  value and the output derivative its source had at the start of the step (fmi2SetRealInputDerivatives, order 1);
* `ecco`: libcosim's ECCO algorithm on the power bonds of the two flange pairs (motor_gearbox_load_ecco/), started at
  the step and capped at it (MaximumStepSize = step; the study's step is ECCO's largest step).
The reference is `zoh` at 1e-5 s.

Per master and step: the relative errors of the mean output speed and of the system efficiency (W_out / W_in at
the flanges over the window), of the amplitude of the motor-current line at f_d (the crack's shaft order, projected
on the mean motor speed's frequency with a Hann window), the CPU time (process time, every thread) and, for ECCO,
its mean step. A run that diverges, that an FMU refuses (a step above its limit, MODEL.md §14.7) or whose master
cannot run it says so in the table instead of numbers. Writes `step_study.csv` and `step_study.png`.
"""

import argparse
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import run  # noqa: E402

REFERENCE_STEP = 1e-5
STEPS = [1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3]
MASTERS = ["zoh", "fmpy_deriv", "ecco"]
RUN_UP, STOP = run.scenario(short=False)
# The explicit exchange of the output flange with the Load's coupling damping d is stable while d h <~ J_fo
# (MODEL.md §14.7): the Load's default d and GearTrain's output flange with its coupling hub.
LOAD_DAMPING = 20.0  # [N m s/rad]
J_FO = 0.020234  # [kg m²]
# The signals the metrics need: (column, instance, variable).
SIGNALS = [
    ("motor_w", "motor", "shaft.w"),
    ("motor_current", "motor", "current"),
    ("tau_in", "gearbox", "input_shaft.tau"),
    ("w_out", "gearbox", "output_shaft.w"),
    ("tau_out", "load", "flange.tau"),
]


class Refused(Exception):
    """The master or an FMU would not run the combination (the reason is the message)."""


def ecco_execution(step):
    """libcosim's ECCO over the system of motor_gearbox_load_ecco/ with a power bond on each flange pair, built
    through the API: libcosim 0.0.6's OSP parser refuses a file with more than one bond (README), so the file bonds
    only the output flange. The bonds are the file's connections grouped by the pair of simulators they join
    (each pair: one connection each way); ECCO starts at `step` and never exceeds it."""
    import xml.etree.ElementTree as ET

    from libcosimpy.CosimAlgorithm import CosimAlgorithm, EccoParams
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimSlave import CosimLocalSlave

    root = ET.parse(run.ECCO_OSP).getroot()
    ns = {"osp": root.tag.split("}")[0][1:]}
    config = {e.tag.split("}")[1]: float(e.text) for e in root.find("osp:EccoConfiguration", ns)}
    params = EccoParams(
        safety_factor=config["SafetyFactor"], step_size=step, min_step_size=min(config["MinimumStepSize"], step),
        max_step_size=step, min_change_rate=config["MinimumChangeRate"],
        max_change_rate=config["MaximumChangeRate"], abs_tolerance=config["AbsoluteTolerance"],
        rel_tolerance=config["RelativeTolerance"], p_gain=config["ProportionalGain"], i_gain=config["IntegralGain"],
    )
    algorithm = CosimAlgorithm.create_ecco_algorithm(params)
    execution = CosimExecution.from_algorithm(algorithm)
    slaves, index = [], {}
    for sim in root.iterfind(".//osp:Simulator", ns):
        slaves.append(CosimLocalSlave(str((run.ECCO_OSP.parent / sim.get("source")).resolve()), sim.get("name")))
        index[sim.get("name")] = execution.add_local_slave(slaves[-1])
    refs = {n: {v.name.decode(): v.reference for v in execution.slave_variables(i)} for n, i in index.items()}
    for sim in root.iterfind(".//osp:Simulator", ns):
        for iv in sim.iterfind(".//osp:InitialValue", ns):
            name, value = sim.get("name"), iv[0]
            vr = refs[name][iv.get("variable")]
            if value.tag.endswith("Integer"):
                assert execution.integer_initial_value(index[name], vr, int(value.get("value")))
            else:
                assert execution.real_initial_value(index[name], vr, float(value.get("value")))
    bonds = {}
    for c in root.iterfind(".//osp:VariableConnection", ns):
        ends = {v.get("causality"): (v.get("simulator"), v.get("name")) for v in c.iterfind("osp:Variable", ns)}
        (a, x), (b, y) = ends["output"], ends["input"]
        assert execution.connect_real_variables(index[a], refs[a][x], index[b], refs[b][y]) == 0
        bonds.setdefault(frozenset([a, b]), {}).setdefault(b, {})["input"] = y
        bonds[frozenset([a, b])].setdefault(a, {})["output"] = x
    for bond in bonds.values():
        (s1, v1), (s2, v2) = bond.items()
        assert algorithm.add_power_bond(index[s1], refs[s1][v1["output"]], refs[s1][v1["input"]],
                                        index[s2], refs[s2][v2["output"]], refs[s2][v2["input"]]) == 0
    return execution, index, refs, (algorithm, slaves)


def run_libcosim(step, out, ecco=False):
    """{column: samples at every communication point, 't': times} from libcosim (fixed step, or ECCO with both
    flange bonds)."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    keep = None
    if ecco:
        execution, index, refs, keep = ecco_execution(step)
    else:
        execution = CosimExecution.from_osp_config_file(osp_path=str(run.osp_variant(out, step=step)))
        index = {s.name.decode(): s.index for s in execution.slave_infos()}
        refs = {n: {v.name.decode(): v.reference for v in execution.slave_variables(i)} for n, i in index.items()}
    for (instance, var), value in run.case_values(RUN_UP, run.CRACK).items():
        assert execution.real_initial_value(index[instance], refs[instance][var], value)
    n_max = round(STOP / min(step, 1e-5 if ecco else step)) + 10
    series = CosimObserver.create_time_series(buffer_size=n_max)
    assert execution.add_observer(observer=series)
    # ECCO reads the bonds' inputs after each step, which libcosim exposes for reading only to an observer that
    # watches every variable: without one the first step-size update fails ("Variable with reference 1 not found
    # in exposed variables").
    watch_all = CosimObserver.create_last_value()
    assert execution.add_observer(observer=watch_all)
    for _, instance, var in SIGNALS:
        assert series.start_time_series(index[instance], refs[instance][var], CosimVariableType.REAL)
    cpu = time.process_time()
    ok = execution.simulate_until(target_time=round(STOP * run.NS))
    cpu = time.process_time() - cpu
    if not ok:
        raise Refused(f"libcosim stopped at t = {execution.status().current_time / run.NS:.4g} s (an FMU failed)")
    del keep
    out_cols = {}
    for name, instance, var in SIGNALS:
        tp, _, v = series.time_series_real_samples(index[instance], refs[instance][var], 1, n_max)
        out_cols[name] = np.asarray(v)
        out_cols["t"] = np.asarray(tp) / run.NS
    return out_cols, cpu


def run_fmpy_derivatives(step, out):
    """The FMPy master with first-order extrapolation (run.run_fmpy(..., derivatives=True))."""
    cpu = time.process_time()
    try:
        result = run.run_fmpy(RUN_UP, STOP, run.CRACK, step=step, derivatives=True, signals=SIGNALS)
    except run.CannotInterpolate as e:
        raise Refused(f"refused: {e}") from None
    except Exception as e:  # an FMU's fmi2Error / fmi2Discard, raised by FMPy
        raise Refused(f"stopped: {e}") from None
    return result, time.process_time() - cpu


def window_of(r):
    return r["t"] > r["t"][-1] - run.STEADY


def integral(x, t):
    return float(np.trapezoid(x, t))


def line_amplitude(x, t, f0):
    """|X(f0)| of x over its window with a Hann window, by projection (works for uneven samples): the amplitude of a
    sine at f0."""
    u = (t - t[0]) / (t[-1] - t[0])
    w = 0.5 - 0.5 * np.cos(2 * np.pi * u)
    x = x - integral(x * w, t) / integral(w, t)
    z = np.trapezoid(x * w * np.exp(-2j * np.pi * f0 * t), t)
    return 2 * abs(z) / integral(w, t)


def metrics(r):
    """(mean output speed [rad/s], efficiency W_out / W_in, f_d line [A]) over the steady window."""
    win = window_of(r)
    t = r["t"][win]
    if not all(np.all(np.isfinite(r[c][win])) for c, _, _ in SIGNALS):
        raise Refused("diverged (non-finite values)")
    span = t[-1] - t[0]
    w_out = integral(r["w_out"][win], t) / span
    w_in = integral(r["tau_in"][win] * r["motor_w"][win], t)
    eta = integral(r["tau_out"][win] * r["w_out"][win], t) / w_in
    fd = integral(r["motor_w"][win], t) / span / (2 * np.pi)
    return w_out, eta, line_amplitude(r["motor_current"][win], t, fd)


def study(steps, masters, out):
    ref, ref_cpu = run_libcosim(REFERENCE_STEP, out)
    reference = metrics(ref)
    print(f"reference (zoh, {REFERENCE_STEP:g} s, CPU {ref_cpu:.1f} s): mean output speed {reference[0]:.6f} rad/s, "
          f"efficiency {reference[1]:.6f}, f_d line {reference[2]:.4e} A")
    rows = []
    for master in masters:
        for step in steps:
            note = ""
            if LOAD_DAMPING * step > J_FO:
                note = f"d h = {LOAD_DAMPING * step:.3g} > J_fo = {J_FO:.3g}"
            try:
                if master == "zoh":
                    r, cpu = run_libcosim(step, out)
                elif master == "ecco":
                    r, cpu = run_libcosim(step, out, ecco=True)
                else:
                    r, cpu = run_fmpy_derivatives(step, out)
                m = metrics(r)
                errors = [m[0] / reference[0] - 1, m[1] / reference[1] - 1, m[2] / reference[2] - 1]
                if abs(errors[0]) > 0.5:
                    raise Refused(f"unstable (mean output speed {m[0]:.4g} rad/s)")
                mean_step = float(np.mean(np.diff(r["t"])))
                rows.append((master, step, *errors, cpu, mean_step, note))
            except Refused as e:
                rows.append((master, step, np.nan, np.nan, np.nan, np.nan, np.nan, f"{e}; {note}".strip("; ")))
            print(format_row(rows[-1]), flush=True)
    return reference, rows


HEADER = f"{'master':11s} {'step [s]':>9s} {'speed err':>10s} {'eta err':>10s} {'f_d err':>9s} {'CPU [s]':>8s} " \
         f"{'mean h [s]':>10s}  note"


def format_row(row):
    master, step, e_w, e_eta, e_fd, cpu, h, note = row
    if np.isnan(e_w):
        return f"{master:11s} {step:9.0e} {'--':>10s} {'--':>10s} {'--':>9s} {'--':>8s} {'--':>10s}  {note}"
    return (f"{master:11s} {step:9.0e} {e_w:+10.2e} {e_eta:+10.2e} {e_fd:+9.1%} {cpu:8.2f} {h:10.2e}  {note}")


def plot(path, rows):
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 4, figsize=(16, 4.2))
    labels = ["|mean output speed error|", "|efficiency error|", "|f_d line error|", "CPU time [s]"]
    for master in sorted({r[0] for r in rows}):
        sel = [r for r in rows if r[0] == master and not np.isnan(r[2])]
        if not sel:
            continue
        h = [r[1] for r in sel]
        for ax, k in zip(axes, [2, 3, 4, 5]):
            y = [abs(r[k]) for r in sel]
            ax.loglog(h, y, "o-", label=master)
    for ax, label in zip(axes, labels):
        ax.set_xlabel("communication step [s]")
        ax.set_title(label, fontsize=9)
        ax.grid(alpha=0.3, which="both")
    for ax, goal in zip(axes[:3], [5e-3, 5e-3, 0.1]):
        ax.axhline(goal, color="gray", ls="--", lw=0.8)
        ax.axvline(1e-3, color="gray", ls=":", lw=0.8)
    axes[0].legend(fontsize=8)
    fig.suptitle("Motor -> GearTrain -> Load, cracked: errors against the 1e-5 s reference (dashed: the goals at 1e-3 s)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", default=str(run.REPO / "results" / "drivetrain" / "step_study"))
    parser.add_argument("--steps", default=",".join(f"{s:g}" for s in STEPS))
    parser.add_argument("--masters", default=",".join(MASTERS))
    args = parser.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    steps = [float(s) for s in args.steps.split(",")]
    reference, rows = study(steps, args.masters.split(","), out)
    print()
    print(HEADER)
    for row in rows:
        print(format_row(row))
    with open(out / "step_study.csv", "w") as fh:
        fh.write("master,step_s,speed_error,efficiency_error,fd_line_error,cpu_s,mean_step_s,note\n")
        for row in rows:
            fh.write(",".join(str(x) for x in row[:-1]) + f",\"{row[-1]}\"\n")
    plot(out / "step_study.png", rows)
    print(f"wrote {out / 'step_study.csv'}, {out / 'step_study.png'}")


if __name__ == "__main__":
    main()

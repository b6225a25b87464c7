"""The motor current as a sensor of the crack-detection study (MODEL.md §15.6): the drive train Motor.fmu ->
GearTrain.fmu (coupling = speed_torque) -> Load.fmu at the paper's rig (motor 40 Hz, 265 N.m at the gearbox
output), run in FMPy by the Jacobi master of run.py, healthy runs for the band and a crack sweep, each run a task
on dask.distributed.

    cargo xtask fmu --native && scripts/python-env.sh
    .venv/bin/python examples/drivetrain/diagnose_current.py [--workers 2] [--crack-steps 15] [--seed 1]
        [--out results/diagnose_current]

Runs. Every run starts the three FMUs afresh at the set speed (Motor's shaft.w_start = 2 pi 40 rad/s with the
set-point reached at t = 0, GearTrain's w_in the same and T_out the load's torque, Load's inertia at the output speed
2 pi 40 / i_tot, its coupling untwisted), lets the drive's 16 Hz mode (the train on the input shaft under the speed
loop, decay rate 2.6 1/s; examples/drivetrain/README.md) ring down for `--settle` s (3.5 s: its current amplitude from
6 A to below 1 mA), then records `--revolutions` + 2 I1 revolutions at the communication step
h = 1 / (40 Hz * 29 * 8), 8 samples per stage-I mesh period (one revolution more than averaged for the first
reference and one for the rounding of the last). Starting at speed instead of run.py's 2 s run-up from standstill
reaches the same steady state 2 s sooner. Healthy runs (`--healthy-runs`, at least 20): the
load torque T0 + c w^2 (Load's T0 and c) times 1 + 0.02 g and the transmission-error phase of every mesh moved by
0.1 g' rad (GearTrain's `params_file`: options.te_phase = radians), g and g' standard normal from two seeded
streams (numpy's, not the Rust study's SplitMix64: other draws than `gearsim diagnose` for the same seed). Sweep: the
nominal load and TE phase, crack.length = q_max i / n, i = 0 ... n (`--crack-steps`), q_max = 1.5011 mm.

Sensors. The motor current (Motor's `current`, the torque-producing current tau_airgap / k_t) and, from the same
runs, GearTrain's F_I. Measurement noise: white Gaussian, 10 % (`--noise`) of the sensor's standard deviation
averaged over the healthy runs, a fresh draw per run and sensor. Each is resampled by the gearbox input-shaft angle
`input_shaft.phi` (29 * 8 samples per revolution) and averaged over `--revolutions` whole revolutions from the first
one (`geartrain.synchronous_average`); `geartrain.condition_indicators` gives the indicators (NA4, NB4 against the
healthy averages) and `geartrain.detection` the band mean +- 3 sigma and the detection lengths, the rule of
`gearsim diagnose`.

Writes <out>/indicators.csv (every run, sensor, indicator), <out>/detection.csv and <out>/detection.md (band and
first / sustained detection length per sensor and indicator), <out>/trend_current.png and <out>/trend_F_I.png, and
prints the wall time of the runs and their CPU time.
"""

import argparse
import csv
import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import geartrain

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
MOTOR_HZ = 40.0  # Motor's default set-point 2 pi 40 rad/s
Z_I1 = 29
SAMPLES_PER_MESH = 8
SAMPLES_PER_REVOLUTION = Z_I1 * SAMPLES_PER_MESH
STEP = 1.0 / (MOTOR_HZ * SAMPLES_PER_REVOLUTION)  # [s] the communication step
LOAD_T0, LOAD_C = 26.5, 5.861  # Load's defaults: T0 + c w^2 = 265 N.m at the gearbox output at motor 40 Hz
LOAD_SCATTER = 0.02
TE_PHASE_SCATTER = 0.1  # [rad]
TE_PHASE_STREAM = 0x7E9A5E  # mixed into the seed for the phase offsets, as the Rust study does
SENSORS = {"current": ("motor", "current"), "F_I": ("gearbox", "F_I")}
SIGNALS = [(name, instance, var) for name, (instance, var) in SENSORS.items()]
SIGNALS += [("phi", "gearbox", "input_shaft.phi")]
SHOWN = ["FM0", "FM4", "NA4", "NB4", "M6A", "ER", "SL", "SER"]


def run_specs(healthy_runs, crack_steps, seed, q_max_mm):
    """[(kind, load factor, TE-phase offset [rad], crack [mm])]: the healthy runs, then the sweep 0 ... q_max."""
    loads = np.random.default_rng(seed).standard_normal(healthy_runs)
    phases = np.random.default_rng(seed ^ TE_PHASE_STREAM).standard_normal(healthy_runs)
    specs = [("healthy", 1.0 + LOAD_SCATTER * float(g), TE_PHASE_SCATTER * float(p), 0.0) for g, p in zip(loads, phases)]
    specs += [("sweep", 1.0, 0.0, q_max_mm * i / crack_steps) for i in range(crack_steps + 1)]
    return specs


def te_phase_file(offset, directory):
    """A parameter file moving the TE phase of every mesh by `offset` [rad] from pair entry (ψ_j = 0), or None."""
    if offset == 0.0:
        return None
    path = Path(directory) / f"te_phase_{offset:+.12f}.toml"
    entries = ", ".join([f"{{ radians = {float(offset)!r} }}"] * 4)
    path.write_text(f"[options]\nte_phase = [{entries}]\n", encoding="utf-8")
    return str(path)


def total_ratio():
    """i_tot = (z_I2 / z_I1) (z_II2 / z_II1) (1 + z_r / z_s) of the paper's train (39.41)."""
    gears = geartrain.default_params()["gears"]
    z = {name: gears[name]["teeth"] for name in ("i1", "i2", "ii1", "ii2", "sun", "ring")}
    return z["i2"] / z["i1"] * z["ii2"] / z["ii1"] * (1 + z["ring"] / z["sun"])


def start_values(load_factor):
    """The start values of a run at the set speed under the load torque times `load_factor`."""
    w = 2 * math.pi * MOTOR_HZ
    w_out = w / total_ratio()
    t0, c = LOAD_T0 * load_factor, LOAD_C * load_factor
    return {
        ("motor", "shaft.w_start"): w,
        ("gearbox", "w_in"): w,
        ("gearbox", "T_out"): t0 + c * w_out**2,
        ("load", "load.w_start"): w_out,
        ("load", "load.T0"): t0,
        ("load", "load.c"): c,
    }


def record(spec, settle, revolutions, directory):
    """One run of the drive train: {signal: array} over the recorded window and the run's CPU seconds."""
    sys.path.insert(0, str(HERE))
    import run as drivetrain

    _, load_factor, te_offset, crack_mm = spec
    values = start_values(load_factor)
    params_file = te_phase_file(te_offset, directory)
    if params_file:
        values[("gearbox", "params_file")] = params_file
    stop = settle + (revolutions + 2) / MOTOR_HZ
    cpu = time.process_time()
    # run_up = 0: the set-point is at full speed from t = 0
    out = drivetrain.run_fmpy(0.0, stop, crack_mm * 1e-3, step=STEP, signals=SIGNALS, start_values=values,
                              record_from=settle)
    return out, time.process_time() - cpu


def averaged(signal, angle, sigma, rng, revolutions):
    """`signal` with white noise of standard deviation `sigma`, averaged over exactly `revolutions` whole
    revolutions of `angle` from its first reference (a whole multiple of 2 pi)."""
    measured = signal + rng.normal(0.0, sigma, signal.shape)
    turns = angle / (2 * math.pi)
    first = int(np.argmax(turns >= math.ceil(turns[0])))
    # the sample that closes the last averaged revolution, one more for the interpolation at its end
    last = int(np.argmax(turns >= math.ceil(turns[0]) + revolutions)) + 1
    if last <= first + 1 or last >= len(signal):
        raise ValueError(f"the recording spans fewer than {revolutions} whole revolutions after its first reference")
    window = slice(max(first - 1, 0), last + 1)
    tsa = geartrain.synchronous_average(measured[window], angle[window], SAMPLES_PER_REVOLUTION)
    if tsa["revolutions"] != revolutions:
        raise ValueError(f"averaged {tsa['revolutions']} revolutions, not {revolutions}")
    return tsa["average"]


def study(records, specs, noise, revolutions, seed, band_sigmas=3.0):
    """Per sensor: the indicators of every run, the bands and the detection lengths."""
    healthy = [k for k, s in enumerate(specs) if s[0] == "healthy"]
    sweep = [k for k, s in enumerate(specs) if s[0] == "sweep"]
    crack = [specs[k][3] for k in sweep]
    result = {}
    for n, sensor in enumerate(SENSORS):
        sigma = noise * float(np.mean([np.std(records[k][sensor]) for k in healthy]))
        rng = np.random.default_rng([seed, n])
        averages = [averaged(r[sensor], r["phi"], sigma, rng, revolutions) for r in records]
        baseline = [averages[k] for k in healthy]
        values = [geartrain.condition_indicators(a, Z_I1, healthy=baseline) for a in averages]
        detection = {
            name: geartrain.detection([values[k][name] for k in healthy], crack, [values[k][name] for k in sweep],
                                      band_sigmas=band_sigmas)
            for name in values[0]
        }
        result[sensor] = {"sigma": sigma, "values": values, "detection": detection}
    return result


def write_outputs(out, specs, result, settings):
    out.mkdir(parents=True, exist_ok=True)
    names = list(next(iter(result.values()))["detection"])
    with open(out / "indicators.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["sensor", "run", "kind", "load_factor", "te_phase_offset", "crack_mm"] + names)
        for sensor, r in result.items():
            for k, (spec, v) in enumerate(zip(specs, r["values"])):
                w.writerow([sensor, k, *spec] + [repr(v[name]) for name in names])
    with open(out / "detection.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["sensor", "indicator", "band_mean", "band_std", "band_lower", "band_upper", "healthy_runs",
                    "detection_mm", "sustained_detection_mm", "value_at_q_max"])
        for sensor, r in result.items():
            for name, d in r["detection"].items():
                w.writerow([sensor, name, d["mean"], d["std"], d["lower"], d["upper"], d["runs"],
                            "" if d["detection_mm"] is None else d["detection_mm"],
                            "" if d["sustained_detection_mm"] is None else d["sustained_detection_mm"],
                            r["values"][-1][name]])
    cell = lambda q: "-" if q is None else f"{q:.3f}"
    lines = [
        f"Detection length [mm] of a crack on one I1 tooth in the drive train Motor -> GearTrain -> Load "
        f"(motor 40 Hz, 265 N.m at the gearbox output): the first crack length of the sweep whose indicator "
        f"leaves the healthy band mean +- 3 sigma over {settings['healthy_runs']} healthy runs (load torque varied by "
        f"{100 * LOAD_SCATTER:g} % rms, transmission-error phase by {TE_PHASE_SCATTER:g} rad rms, white measurement "
        f"noise {100 * settings['noise']:g} % of each sensor's healthy standard deviation, {settings['revolutions']} "
        f"revolutions of input_shaft.phi averaged; started at speed, recorded from {settings['settle']:g} s, "
        f"step {STEP:.4e} s), then the length from which every longer crack stays outside "
        f"('first / sustained'); '-' = not detected up to the deepest crack.",
        "",
        "| indicator | " + " | ".join(result) + " |",
        "|---|" + "---|" * len(result),
    ]
    for name in names:
        row = [f"{cell(r['detection'][name]['detection_mm'])} / {cell(r['detection'][name]['sustained_detection_mm'])}"
               for r in result.values()]
        lines.append(f"| {name} | " + " | ".join(row) + " |")
    (out / "detection.md").write_text("\n".join(lines) + "\n", encoding="utf-8")


def plot_trends(out, specs, result):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sweep = [k for k, s in enumerate(specs) if s[0] == "sweep"]
    healthy = [k for k, s in enumerate(specs) if s[0] == "healthy"]
    crack = np.array([specs[k][3] for k in sweep])
    for sensor, r in result.items():
        fig, axes = plt.subplots(2, 4, figsize=(13, 6), sharex=True)
        for ax, name in zip(axes.flat, SHOWN):
            d = r["detection"][name]
            ax.axhspan(d["lower"], d["upper"], color="tab:green", alpha=0.25, label="healthy band")
            ax.plot(np.zeros(len(healthy)), [r["values"][k][name] for k in healthy], "o", ms=3, color="tab:green")
            ax.plot(crack, [r["values"][k][name] for k in sweep], ".-", color="tab:red", label="sweep")
            if d["sustained_detection_mm"] is not None:
                ax.axvline(d["sustained_detection_mm"], color="k", ls="--", lw=0.8, label="sustained")
            ax.set_title(name)
        for ax in axes[-1]:
            ax.set_xlabel("crack length [mm]")
        axes[0, 0].legend(fontsize=7)
        fig.suptitle(f"drive train at motor 40 Hz: {sensor} (averaged over input_shaft.phi), band mean +- 3 sigma")
        fig.tight_layout()
        fig.savefig(out / f"trend_{sensor}.png", dpi=100)
        plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--healthy-runs", type=int, default=20)
    parser.add_argument("--crack-steps", type=int, default=15)
    parser.add_argument("--noise", type=float, default=0.1)
    parser.add_argument("--revolutions", type=int, default=8)
    parser.add_argument("--settle", type=float, default=3.5, help="start of the recording [s]")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", default=str(REPO / "results" / "diagnose_current"))
    args = parser.parse_args(argv)
    if args.healthy_runs < 20:
        sys.exit(f"--healthy-runs = {args.healthy_runs} is outside the allowed range: >= 20")
    if args.crack_steps < 1:
        sys.exit(f"--crack-steps = {args.crack_steps} is outside the allowed range: >= 1")
    if args.revolutions < 2:
        sys.exit(f"--revolutions = {args.revolutions} is outside the allowed range: >= 2")
    if not 0.0 <= args.noise <= 10.0:
        sys.exit(f"--noise = {args.noise} is outside the allowed range: 0 ..= 10")
    if not args.settle >= 0.0:
        sys.exit(f"--settle = {args.settle} is outside the allowed range: >= 0 s")
    for fmu in ["Motor.fmu", "GearTrain.fmu", "Load.fmu"]:
        if not (REPO / "target" / "fmu" / fmu).exists():
            sys.exit(f"target/fmu/{fmu} does not exist: run `cargo xtask fmu --native` first")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    specs = run_specs(args.healthy_runs, args.crack_steps, args.seed, geartrain.deepest_crack_mm())

    from geartrain.study import close, connect

    client = connect(None, args.workers, 30.0)
    try:
        with tempfile.TemporaryDirectory(prefix="diagnose_current_") as scratch:  # the TE-phase parameter files
            start = time.perf_counter()
            futures = [client.submit(record, s, args.settle, args.revolutions, scratch, pure=False) for s in specs]
            runs = client.gather(futures)
            wall = time.perf_counter() - start
    finally:
        close(client)
    records = [r for r, _ in runs]
    cpu = sum(c for _, c in runs)
    result = study(records, specs, args.noise, args.revolutions, args.seed)
    settings = {**vars(args)}
    write_outputs(out, specs, result, settings)
    plot_trends(out, specs, result)
    print(f"{len(specs)} runs of {args.settle + (args.revolutions + 2) / MOTOR_HZ:.3f} s at h = {STEP:.4e} s on "
          f"{args.workers} workers: {wall:.1f} s wall, {cpu:.1f} s CPU in the runs")
    print((out / "detection.md").read_text(encoding="utf-8"))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()

"""A crack that grows during a co-simulation, seen as a monitoring system sees it (a script, not a timed test).

    cargo xtask fmu --native
    .venv/bin/python examples/growing_crack.py [--seconds 24] [--out results/growing_crack]

GearTrain.fmu runs the paper's rig (the input shaft at 40 Hz through `excitation_input = shaft_speed`, flash
temperature on, MODEL.md §15.4) in FMPy at 16 samples per stage-I mesh period. The input `crack.length` changes once
per simulated second: healthy for the first `--healthy` seconds, then a crack of `--start-mm` that grows by the
Paris law da/dN = C ΔK^m with ΔK = Y Δσ √(π a), Δσ = F_max / (b m Y_L) the Lewis root stress of I1 under the
largest stage-I mesh force F_max of the second just simulated (so the growth follows the computed tooth load).
Assumptions (stated, not fitted): C = 1e-11 m/cycle per (MPa √m)^m and m = 3 (a steel of the Paris range),
Y = 1.12 (edge crack), Y_L = 0.36 (Lewis form factor of 29 teeth at 20°), one load cycle per I1 revolution; and
the time compression: each simulated revolution stands for K revolutions of service, with K chosen so that the
Paris life from `--start-mm` to the deepest crack of the stiffness model under the nominal mesh force fits into the
cracked part of the run. Each change of `crack.length` rebuilds the stage-I table (cached by value); the script
reports what that step costs.

The sensor is the stage-I mesh force F_I (the housing accelerometer's proxy) with white measurement noise of 10 %
of its healthy standard deviation, resampled by the input-shaft angle `input_shaft.phi` and averaged over sliding
windows of 8 revolutions (`geartrain.synchronous_average`); each window gives the indicators of
`geartrain.condition_indicators` (NA4 normalised by the healthy windows). The healthy windows give the band mean
± 3σ. Writes `<out>/growing_crack.csv` (one row per window) and `<out>/growing_crack.png`.
"""

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

import geartrain

REPO = Path(__file__).resolve().parents[1]
MOTOR_HZ = 40.0
SAMPLES_PER_MESH = 16
WINDOW_REVOLUTIONS = 8
NOISE = 0.1
BAND_SIGMAS = 3.0
# Paris law and stress model (see the module documentation)
PARIS_C = 1e-11  # m/cycle per (MPa sqrt(m))^m
PARIS_M = 3.0
EDGE_FACTOR = 1.12
LEWIS_FORM_FACTOR = 0.36
SHOWN = ["FM4", "NA4", "M6A", "SL"]


def root_stress_mpa(force, face_width, module):
    """Lewis root bending stress of I1 [MPa] under the mesh force `force` [N]."""
    return force / (face_width * module * LEWIS_FORM_FACTOR) / 1e6


def paris_coefficient(stress_mpa):
    """k of da/dN = k a^(3/2) [m^(-1/2) per cycle] at the stress range `stress_mpa` (m = 3, a in m)."""
    return PARIS_C * (EDGE_FACTOR * stress_mpa * math.sqrt(math.pi)) ** PARIS_M


def paris_cycles(a0, a1, stress_mpa):
    """Cycles from a0 to a1 [m] at a constant stress range: 2/k (a0^(-1/2) - a1^(-1/2))."""
    return 2.0 / paris_coefficient(stress_mpa) * (a0**-0.5 - a1**-0.5)


def paris_grown(a, cycles, stress_mpa, a_max):
    """The crack length after `cycles` at a constant stress range, from the same closed form (the growth is
    singular in finite life, so a step of explicit Euler would miss it), at most a_max."""
    inverse_root = a**-0.5 - 0.5 * paris_coefficient(stress_mpa) * cycles
    return a_max if inverse_root <= a_max**-0.5 else inverse_root**-2


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--fmu", default=str(REPO / "target" / "fmu" / "GearTrain.fmu"))
    parser.add_argument("--seconds", type=int, default=24, help="simulated seconds")
    parser.add_argument("--healthy", type=int, default=4, help="healthy seconds at the start (the band)")
    parser.add_argument("--start-mm", type=float, default=0.1, help="crack length at the first cracked second [mm]")
    parser.add_argument("--seed", type=int, default=1, help="seed of the measurement noise")
    parser.add_argument("--out", default=str(REPO / "results" / "growing_crack"))
    args = parser.parse_args(argv)
    if args.seconds < args.healthy + 2 or args.healthy < 2:
        sys.exit("--seconds must exceed --healthy by 2 and --healthy be at least 2")
    fmu_path = Path(args.fmu)
    if not fmu_path.exists():
        sys.exit(f"{fmu_path} does not exist: run `cargo xtask fmu --native` first")

    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    params = geartrain.default_params()
    i1 = params["gears"]["i1"]
    teeth, face_width, module = i1["teeth"], i1["face_width"], i1["module"]
    q_max = geartrain.deepest_crack_mm() * 1e-3

    md = read_model_description(str(fmu_path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(fmu_path)), modelIdentifier="GearTrain",
                    instanceName="growing_crack")
    fmu.instantiate()
    fmu.setInteger([vr["excitation_input"]], [2])
    fmu.setReal([vr["w_in"]], [2 * math.pi * MOTOR_HZ])
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()

    samples_per_revolution = SAMPLES_PER_MESH * teeth
    h = 1.0 / (MOTOR_HZ * samples_per_revolution)
    steps_per_second = round(1.0 / h)
    outputs = [vr["F_I"], vr["input_shaft.phi"]]
    force, angle = np.empty(args.seconds * steps_per_second), np.empty(args.seconds * steps_per_second)
    crack = np.zeros(args.seconds)
    cracked_seconds = args.seconds - args.healthy
    nominal_force = None
    compression = None
    q = 0.0
    rebuild_step, plain_step = [], []
    t, k = 0.0, 0
    start = time.process_time()
    for second in range(args.seconds):
        if second == args.healthy:
            q = args.start_mm * 1e-3
        elif second > args.healthy:
            # the Paris growth over the second just simulated, under its largest mesh force
            f_max = float(np.max(force[k - steps_per_second:k]))
            q = paris_grown(q, MOTOR_HZ * compression, root_stress_mpa(f_max, face_width, module), q_max)
        if second == args.healthy - 1:
            nominal_force = float(np.max(force[steps_per_second:k]))  # the first second holds the start transient
            stress = root_stress_mpa(nominal_force, face_width, module)
            compression = paris_cycles(args.start_mm * 1e-3, q_max, stress) / (MOTOR_HZ * cracked_seconds)
        crack[second] = q
        fmu.setReal([vr["crack.length"]], [q])
        for n in range(steps_per_second):
            c = time.perf_counter()
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            (rebuild_step if n == 0 and second >= args.healthy else plain_step).append(time.perf_counter() - c)
            force[k], angle[k] = fmu.getReal(outputs)
            t += h
            k += 1
    cpu = time.process_time() - start
    fmu.terminate()
    fmu.freeInstance()

    rng = np.random.default_rng(args.seed)
    healthy_std = float(np.std(force[steps_per_second:args.healthy * steps_per_second]))
    measured = force + rng.normal(0.0, NOISE * healthy_std, force.shape)
    window = WINDOW_REVOLUTIONS * samples_per_revolution
    rows = []
    for second in range(1, args.seconds):  # the first second holds the start transient
        s0 = second * steps_per_second
        for w in range(steps_per_second // window):
            # one sample more than the window, for the first revolution's reference
            lo, hi = s0 + w * window, s0 + (w + 1) * window + samples_per_revolution
            if hi > len(force):
                break
            avg = geartrain.synchronous_average(measured[lo:hi], angle[lo:hi], samples_per_revolution)
            rows.append((lo * h, crack[second], avg["average"]))
    healthy_averages = [r[2] for r in rows if r[1] == 0.0]
    table = []
    for t0, q, avg in rows:
        ind = geartrain.condition_indicators(avg, teeth, healthy=healthy_averages)
        table.append([t0, q * 1e3] + [ind[name] for name in SHOWN])
    table = np.array(table)
    healthy = table[:, 1] == 0.0
    band = {name: (table[healthy, 2 + i].mean(), table[healthy, 2 + i].std()) for i, name in enumerate(SHOWN)}

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    np.savetxt(out / "growing_crack.csv", table, delimiter=",", header="t_s,crack_mm," + ",".join(SHOWN),
               comments="")
    print(f"{args.seconds} s simulated at h = {h:.3e} s in {cpu:.1f} s CPU (real-time factor {args.seconds / cpu:.2f}); "
          f"the step after a crack change (stage-I table rebuilt) took {1e3 * np.median(rebuild_step):.2f} ms "
          f"(median of {len(rebuild_step)}), an ordinary step {1e3 * np.median(plain_step):.3f} ms")
    print(f"time compression K = {compression:.3g} service revolutions per simulated revolution "
          f"(nominal F_max {nominal_force:.0f} N, Lewis root stress {root_stress_mpa(nominal_force, face_width, module):.1f} MPa); "
          f"crack {args.start_mm:.2f} -> {crack[-1] * 1e3:.3f} mm (q_max {q_max * 1e3:.3f} mm)")
    print("first window outside the healthy band mean +- 3 sigma (and from where it stays outside):")
    for i, name in enumerate(SHOWN):
        mean, std = band[name]
        outside = np.abs(table[:, 2 + i] - mean) > BAND_SIGMAS * std
        cracked = ~healthy
        first = np.argmax(outside & cracked) if np.any(outside & cracked) else None
        stays = None
        for j in range(len(table) - 1, -1, -1):
            if not (outside[j] and cracked[j]):
                break
            stays = j
        show = lambda j: "never" if j is None else f"t = {table[j, 0]:.1f} s at {table[j, 1]:.3f} mm"
        print(f"  {name:4s}: first {show(first)}, sustained {show(stays)}")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(SHOWN) + 1, 1, figsize=(8, 2.0 * (len(SHOWN) + 1)), sharex=True)
    axes[0].step(np.arange(args.seconds), crack * 1e3, where="post", color="k")
    axes[0].set_ylabel("crack [mm]")
    axes[0].set_title("Growing crack on one I1 tooth, F_I indicators in sliding 8-revolution windows")
    for i, name in enumerate(SHOWN):
        ax = axes[i + 1]
        mean, std = band[name]
        ax.axhspan(mean - BAND_SIGMAS * std, mean + BAND_SIGMAS * std, color="tab:green", alpha=0.25,
                   label="healthy band")
        ax.plot(table[:, 0], table[:, 2 + i], ".-", ms=3, lw=0.8)
        ax.set_ylabel(name)
    axes[1].legend(loc="upper left")
    axes[-1].set_xlabel("simulated time [s]")
    fig.tight_layout()
    fig.savefig(out / "growing_crack.png", dpi=110)
    print(f"wrote {out / 'growing_crack.csv'} and {out / 'growing_crack.png'}")


if __name__ == "__main__":
    main()

"""A drive cycle through Motor.fmu -> GearTrain.fmu (coupling = speed_torque) -> Load.fmu in libcosim: the NEDC's
shape (four ECE-15 urban parts and the EUDC, 1180 s) scaled to the rig, GearTrain at `fidelity = mean_mesh` outside
the windows of interest and `mesh` inside them.

    cargo xtask fmu --platform linux64 && scripts/python-env.sh --examples
    .venv/bin/python examples/drivetrain/cycle.py [--out results/drivetrain/cycle] [--stop 1180] [--step 1e-3]
        [--windows 300:301,1100:1101] [--mesh-only]

The profile (cycles/nedc_rig.csv, written by `--write-profile` from the segment table below): vehicle speed v [km/h]
piecewise linear between the segment ends; the motor set-point is 2 pi 40 Hz * v / 120 km/h, so that the cycle's top
speed is the rig's operating point (motor 40 Hz). The torque is the Load's road-load law T0 tanh(w/w_s) + c w|w|
(265 N.m at the top speed, Load defaults) and the inertia of the train. The set-point is handed to the Motor's
tunable `setpoint.speed` (with a zero run-up: a step) by libcosim's override manipulator every `--chunk` seconds.

Prints the wall time and the real-time factor of the cycle and of its parts at each fidelity, the energies through
the flanges and the cycle's energy balance; writes `cycle.csv` (per chunk: time, set-point, motor speed, output
speed, flange powers, P_loss, efficiency, T_contact_I, fidelity) and `cycle.png` (speed, loss, temperature).
"""

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import run  # noqa: E402

PROFILE = HERE / "cycles" / "nedc_rig.csv"
TOP_SPEED_KMH = 120.0  # the cycle's top speed, mapped to the rig's motor 40 Hz
MESH, MEAN_MESH = 1, 2  # codes of GearTrain's `fidelity`

# The NEDC (UN ECE R83 / R101 type I test): the ECE-15 urban part (195 s) and the extra-urban part EUDC (400 s),
# each as (time from the part's start [s], speed [km/h]) at the segment ends, linear in between.
ECE15 = [(0, 0), (11, 0), (15, 15), (23, 15), (25, 10), (28, 0), (49, 0), (54, 15), (56, 15), (61, 32), (85, 32),
         (93, 10), (96, 0), (117, 0), (122, 15), (124, 15), (133, 35), (135, 35), (143, 50), (155, 50), (163, 35),
         (176, 35), (178, 35), (185, 10), (188, 0), (195, 0)]
EUDC = [(0, 0), (20, 0), (25, 15), (27, 15), (36, 35), (38, 35), (46, 50), (48, 50), (61, 70), (111, 70), (119, 50),
        (188, 50), (201, 70), (251, 70), (286, 100), (316, 100), (336, 120), (346, 120), (380, 0), (400, 0)]


def segment_points():
    """(t [s], v [km/h]) of the whole cycle: ECE-15 four times, then the EUDC."""
    points, offset = [], 0.0
    for part in [ECE15] * 4 + [EUDC]:
        for t, v in part:
            if points and t + offset == points[-1][0]:
                continue
            points.append((t + offset, float(v)))
        offset += part[-1][0]
    return np.array(points)


def write_profile(path=PROFILE):
    """The shipped CSV: the cycle at 1 s with the motor set-point of the rig."""
    points = segment_points()
    t = np.arange(0.0, points[-1, 0] + 0.5, 1.0)
    v = np.interp(t, points[:, 0], points[:, 1])
    w = run.W_SET * v / TOP_SPEED_KMH
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savetxt(path, np.column_stack([t, v, w]), delimiter=",", fmt=["%.1f", "%.4f", "%.6f"],
               header="t_s,vehicle_speed_kmh,motor_setpoint_rad_s", comments="")
    return path


def read_profile(path=PROFILE):
    data = np.genfromtxt(path, delimiter=",", names=True)
    return data["t_s"], data["motor_setpoint_rad_s"]


def parse_windows(text):
    if not text:
        return []
    return [tuple(float(x) for x in w.split(":")) for w in text.split(",")]


def in_window(t, windows):
    return any(a <= t < b for a, b in windows)


# Per-step series from libcosim's time-series observer: (column, instance, variable).
SERIES = [
    ("motor_w", "motor", "shaft.w"),
    ("tau_in", "gearbox", "input_shaft.tau"),
    ("w_out", "gearbox", "output_shaft.w"),
    ("tau_out", "load", "flange.tau"),
]
# Sampled at the end of every chunk (last-value observer).
CHUNK_VALUES = [
    ("T_contact_I", "gearbox", "T_contact_I"),
    ("P_loss", "gearbox", "P_loss"),
    ("efficiency", "gearbox", "efficiency"),
]


def run_cycle(step, stop, chunk, windows, mesh_only, out):
    """The cycle in libcosim's fixed-step algorithm at `step` [s]; returns the per-chunk table, the energies and
    the timing."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    osp = run.osp_variant(out, step=step)
    execution = CosimExecution.from_osp_config_file(osp_path=str(osp))
    index = {s.name.decode(): s.index for s in execution.slave_infos()}
    refs = {n: {v.name.decode(): v.reference for v in execution.slave_variables(i)} for n, i in index.items()}
    gb, motor = index["gearbox"], index["motor"]
    available = [c for c in CHUNK_VALUES if c[2] in refs[c[1]]]
    t_profile, w_profile = read_profile()
    # The set-point is a step at t = 0 (no ramp); the profile starts at standstill.
    assert execution.real_initial_value(motor, refs["motor"]["setpoint.run_up_duration"], 0.0)
    assert execution.real_initial_value(motor, refs["motor"]["setpoint.speed"], 0.0)
    start_fidelity = MESH if mesh_only or in_window(0.0, windows) else MEAN_MESH
    assert execution.integer_initial_value(gb, refs["gearbox"]["fidelity"], start_fidelity)
    override = CosimManipulator.create_override()
    assert execution.add_manipulator(manipulator=override)
    last = CosimObserver.create_last_value()
    assert execution.add_observer(observer=last)
    series = CosimObserver.create_time_series(buffer_size=round(2 * chunk / step) + 10)
    assert execution.add_observer(observer=series)
    for _, instance, var in SERIES:
        assert series.start_time_series(index[instance], refs[instance][var], CosimVariableType.REAL)

    rows, energy = [], np.zeros(2)  # [W_in, W_out] [J]
    prev = None  # the last sample (t, P_in, P_out) for the trapezoid
    wall = {MESH: 0.0, MEAN_MESH: 0.0}
    simulated = {MESH: 0.0, MEAN_MESH: 0.0}
    fidelity = start_fidelity
    n_chunks = round(stop / chunk)
    step_no = 0
    wall_total = time.perf_counter()
    for k in range(n_chunks):
        t0, t1 = k * chunk, (k + 1) * chunk
        want = MESH if mesh_only or in_window(t0, windows) else MEAN_MESH
        if want != fidelity:
            assert override.slave_integer_values(gb, [refs["gearbox"]["fidelity"]], [want])
            fidelity = want
        setpoint = float(np.interp(t0 + 0.5 * chunk, t_profile, w_profile))
        assert override.slave_real_values(motor, [refs["motor"]["setpoint.speed"]], [setpoint])
        w0 = time.perf_counter()
        assert execution.simulate_until(target_time=round(t1 * run.NS))
        wall[fidelity] += time.perf_counter() - w0
        simulated[fidelity] += chunk
        n = round(chunk / step)
        cols = {}
        for name, instance, var in SERIES:
            tp, steps, values = series.time_series_real_samples(index[instance], refs[instance][var], step_no + 1, n)
            cols[name] = np.asarray(values)
            cols["t"] = np.asarray(tp) / run.NS
        step_no += n
        p_in = cols["tau_in"] * cols["motor_w"]
        p_out = cols["tau_out"] * cols["w_out"]
        t = cols["t"]
        if prev is not None:
            t = np.r_[prev[0], t]
            p_in, p_out = np.r_[prev[1], p_in], np.r_[prev[2], p_out]
        energy += [np.trapezoid(p_in, t), np.trapezoid(p_out, t)]
        prev = (t[-1], p_in[-1], p_out[-1])
        values = {c[0]: last.last_real_values(index[c[1]], [refs[c[1]][c[2]]])[0] for c in available}
        rows.append([t1, setpoint, cols["motor_w"][-1], cols["w_out"][-1], p_in[-1], p_out[-1],
                     values.get("P_loss", np.nan), values.get("efficiency", np.nan),
                     values.get("T_contact_I", np.nan), fidelity])
    wall_total = time.perf_counter() - wall_total
    return np.array(rows), energy, wall, simulated, wall_total, bool(available)


COLUMNS = "t,setpoint,motor_w,w_out,P_in,P_out,P_loss,efficiency,T_contact_I,fidelity"


def plot(path, table, windows):
    import matplotlib.pyplot as plt

    t = table[:, 0]
    fig, axes = plt.subplots(4, 1, figsize=(11, 10), sharex=True)
    axes[0].plot(t, table[:, 1], lw=0.6, label="set-point")
    axes[0].plot(t, table[:, 2], lw=0.6, label="motor")
    axes[0].set_ylabel("motor speed [rad/s]")
    axes[1].plot(t, table[:, 3], lw=0.6)
    axes[1].set_ylabel("output speed [rad/s]")
    axes[2].plot(t, table[:, 4] - table[:, 5], lw=0.6, label="P_in - P_out (flanges)")
    if np.isfinite(table[:, 6]).any():
        axes[2].plot(t, table[:, 6], lw=0.6, label="P_loss (GearTrain)")
    axes[2].set_ylabel("loss [W]")
    axes[3].plot(t, table[:, 8], lw=0.6)
    axes[3].set_ylabel("T_contact_I [K]")
    for ax in axes:
        for a, b in windows:
            ax.axvspan(a, b, color="tab:red", alpha=0.15)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    axes[2].legend(fontsize=8)
    axes[-1].set_xlabel("t [s]  (shaded: fidelity = mesh)")
    fig.suptitle("NEDC shape on the rig: Motor -> GearTrain (speed_torque) -> Load, libcosim")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", default=str(run.REPO / "results" / "drivetrain" / "cycle"))
    parser.add_argument("--stop", type=float, default=1180.0, help="end of the run [s] (the cycle is 1180 s)")
    parser.add_argument("--step", type=float, default=1e-3, help="communication step [s]")
    parser.add_argument("--chunk", type=float, default=0.1, help="set-point update and trace interval [s]")
    parser.add_argument("--windows", default="300:301,1100:1101", help="mesh windows a:b,c:d [s]")
    parser.add_argument("--mesh-only", action="store_true", help="fidelity = mesh all the way")
    parser.add_argument("--write-profile", action="store_true", help=f"write {PROFILE.name} and stop")
    args = parser.parse_args(argv)
    if args.write_profile:
        print(f"wrote {write_profile()}")
        return
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    windows = parse_windows(args.windows)
    table, energy, wall, simulated, wall_total, has_loss = run_cycle(
        args.step, args.stop, args.chunk, windows, args.mesh_only, out
    )
    np.savetxt(out / "cycle.csv", table, delimiter=",", header=COLUMNS, comments="")
    plot(out / "cycle.png", table, windows)
    print(f"cycle 0-{args.stop:g} s at step {args.step:g} s: wall {wall_total:.1f} s, real-time factor "
          f"{args.stop / wall_total:.1f}x")
    for code, name in [(MEAN_MESH, "mean_mesh"), (MESH, "mesh")]:
        if simulated[code] > 0:
            print(f"  {name}: {simulated[code]:.1f} s simulated in {wall[code]:.1f} s wall "
                  f"({simulated[code] / wall[code]:.1f}x real time)")
    w_in, w_out = energy
    print(f"energies through the flanges: W_in = {w_in:.1f} J, W_out = {w_out:.1f} J, "
          f"W_in - W_out = {w_in - w_out:.1f} J, cycle efficiency W_out / W_in = {w_out / w_in:.5f}")
    if has_loss:
        print("(P_loss traces are sampled per chunk; the balance uses the flanges' per-step powers)")
    print(f"wrote {out / 'cycle.csv'}, {out / 'cycle.png'}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""SciPy peer of the Rust integrator: the same dimensionless equations (44)-(47) of MODEL.md §4.10, built from the
parameters, model constants and mesh tables that `gearsim export` writes, integrated with
scipy.integrate.solve_ivp(method="RK45") at the same tolerances (rtol 1e-6, atol 1e-9) over the same 400 + 400 T_I,
sampled at the same section times tau = n T_I. Prints both wall times, their ratio, RHS evaluations per second and
the agreement of the Poincare samples.

Usage (from the repository root, after `cargo build --release`):
    python3 -m venv .venv-bench && .venv-bench/bin/pip install -r benches/requirements.txt
    .venv-bench/bin/python benches/scipy_peer.py [--omega 2.1] [--case b] [--periods 400]
It runs `target/release/gearsim export --omega W --out <tmp>.json` first (which times the Rust run of that point).
Pinned versions: benches/requirements.txt (numpy 2.2.6, scipy 1.15.3).
"""

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy.integrate import solve_ivp

COLUMNS = 4
NODE_TOL = 1e-9
TAU = 2.0 * math.pi


class JumpTable:
    """Piecewise-linear periodic lookup whose jumps stay sharp (the Rust `dynamics::lookup::JumpTable`)."""

    def __init__(self, values, points_per_cycle, jumps):
        n = len(values)
        self.ppc = float(points_per_cycle)
        self.rows = float(n)
        cycles = n // max(points_per_cycle, 1)
        jump_pos = [(c + (j % 1.0)) * self.ppc for c in range(cycles) for j in jumps]

        def v(i):
            return values[i % n]

        def line_from(i0, i1, origin):
            y0, y1 = v(i0), v(i1)
            b = [y1[k] - y0[k] for k in range(COLUMNS)]
            a = [y0[k] + b[k] * (origin - i0) for k in range(COLUMNS)]
            return a, b

        self.intervals = []
        for i in range(n):
            inside = next((p - i for p in jump_pos if NODE_TOL < p - i <= 1.0 + NODE_TOL), None)
            plain = line_from(i, i + 1, i)
            if inside is None:
                self.intervals.append((plain[0], plain[1], 2.0, plain[0], plain[1]))
            elif inside >= 1.0 - NODE_TOL:
                left = line_from(i - 1, i, i)
                self.intervals.append((left[0], left[1], 2.0, left[0], left[1]))
            else:
                left = line_from(i - 1, i, i)
                right = line_from(i + 1, i + 2, i)
                self.intervals.append((left[0], left[1], inside, right[0], right[1]))

    def eval(self, phase):
        x = phase * self.ppc
        x = x - self.rows * math.floor(x / self.rows)
        i = int(x)
        t = x - i
        if i >= len(self.intervals):
            i, t = 0, 0.0
        a, b, split, a2, b2 = self.intervals[i]
        if t >= split:
            a, b = a2, b2
        return [a[0] + b[0] * t, a[1] + b[1] * t, a[2] + b[2] * t, a[3] + b[3] * t]


def build_model(doc):
    """Constants, lookups and the right-hand side f(tau, y) of the exported model."""
    c = doc["constants"]
    inputs = doc["inputs"]
    full = doc["full_table"]
    meshes = doc["meshes"]
    healthy = doc["stage_i_healthy"]
    jn = doc["derived"]["inertia"]
    r = doc["derived"]["base_radius"]
    tan_alpha = c["tan_alpha"]
    den_q1 = jn["i1"] * r["i2"] ** 2 + jn["i2_ii1"] * r["i1"] ** 2
    den_q4 = jn["i2_ii1"] * r["ii2"] ** 2 + jn["ii2_sun"] * r["ii1"] ** 2

    def column_row(j, i, t):
        lm = t["lambda"][i] * t["mu"][i]
        ad, an = t["arm_driver"][i], t["arm_driven"][i]
        if full:
            stiff = t["k_sum"][i]
        elif j == 0 and healthy is not None:
            stiff = t["k_sum"][i] - healthy["k_sum"][i % len(healthy["k_sum"])]
        else:
            stiff = 0.0
        if j == 0:
            return [stiff, lm * (jn["i1"] * an * r["i2"] + jn["i2_ii1"] * ad * r["i1"]) / den_q1, lm * an / r["i2"], 0.0]
        if j == 1:
            return [stiff, lm * ad / r["ii1"], lm * (jn["i2_ii1"] * an * r["ii2"] + jn["ii2_sun"] * ad * r["ii1"]) / den_q4,
                    lm * an / r["ii2"]]
        if j == 2:
            return [stiff, lm * ad / r["sun"], lm * an / r["planet"], lm * tan_alpha]
        return [stiff, lm * ad / r["planet"], lm * tan_alpha, 0.0]

    lookups = []
    for j, t in enumerate(meshes):
        rows = [column_row(j, i, t) for i in range(len(t["k_sum"]))]
        jumps = sorted({0.0, t["exit_phase"] % 1.0, t["pitch_phase"] % 1.0})
        dedup = [jumps[0]] + [x for a, x in zip(jumps, jumps[1:]) if abs(x - a) >= 1e-12]
        lookups.append(JumpTable(rows, t["points_per_cycle"], dedup))

    n = c["planets"]
    m = 2 + 2 * n
    phase_index = 2 * m
    inv = c["inv"]
    a1, a2, a3, a4, ms, mc, mp = (inv[k] for k in ("a1", "a2", "a3", "a4", "s", "c", "p"))
    damping, beta, te_amp, ratio = c["damping"], c["beta"], c["te"], c["ratio"]
    k_avg, k_amp, kpc, kps = c["k_avg"], c["k_amp"], c["k_phase_cos"], c["k_phase_sin"]
    inv_we2 = 1.0 / (c["omega_e"] ** 2)
    consistent = c["consistent_carrier"]
    input_forcing = c["input_per_torque"] * inputs["input_torque"]
    output_forcing = c["output_per_torque"] * inputs["output_torque"]
    mesh_of = [0, 1] + [2] * n + [3] * n
    counter = {"rhs": 0}

    def dead_zone(u, b):
        return u - b if u > b else (u + b if u < -b else 0.0)

    def make_rhs(omega):
        def rhs(_tau, y):
            counter["rhs"] += 1
            phi = y[phase_index]
            ph = (phi, phi * ratio[1], phi * ratio[2], phi * ratio[3])
            col = [lookups[j].eval(ph[j]) for j in range(4)]
            k = [0.0] * 4
            te = [0.0] * 4
            for j in range(4):
                x = TAU * (ph[j] - math.floor(ph[j]))
                s, co = math.sin(x), math.cos(x)
                k[j] = k_avg[j] + k_amp[j] * (co * kpc[j] - s * kps[j]) + col[j][0]
                w = omega * ratio[j]
                te[j] = te_amp[j] * w * w * s
            q1, q2 = col[0][1], col[0][2]
            q3, q4, q6 = col[1][1], col[1][2], col[1][3]
            q5, q7, tan_sp = col[2][1], col[2][2], col[2][3]
            q8, tan_rp = col[3][1], col[3][2]
            g = [damping[mesh_of[i]] * y[m + i] + inv_we2 * k[mesh_of[i]] * dead_zone(y[i], beta[mesh_of[i]])
                 for i in range(m)]
            g_i, g_ii = g[0], g[1]
            g_sp, g_rp = g[2:2 + n], g[2 + n:]
            sum_sp = sum(g_sp) * (1.0 - q5)
            if consistent:
                carrier = sum((1.0 - tan_sp) * a + (1.0 - tan_rp) * b for a, b in zip(g_sp, g_rp)) * mc
            else:
                carrier = (sum(g_sp) + sum(g_rp)) * mc
            dy = np.empty(len(y))
            dy[:m] = y[m:2 * m]
            dy[m + 0] = -(1.0 - q1) * g_i * a1 + (1.0 - q3) * g_ii * a2 + input_forcing + te[0]
            dy[m + 1] = -(1.0 - q4) * g_ii * a3 + (1.0 - q2) * g_i * a2 + sum_sp * a4 + te[1]
            sun = -sum_sp * ms + (1.0 - q6) * g_ii * a4
            for kk in range(n):
                planet = ((1.0 - q7) * g_sp[kk] - (1.0 - q8) * g_rp[kk]) * mp
                dy[m + 2 + kk] = sun - planet - carrier + output_forcing + te[2]
                dy[m + 2 + n + kk] = planet - carrier + output_forcing + te[3]
            dy[phase_index] = omega / TAU
            return dy

        return rhs

    return make_rhs, counter, m


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--omega", type=float, default=2.1)
    ap.add_argument("--case", default="b")
    ap.add_argument("--periods", type=int, default=400)
    ap.add_argument("--gearsim", default=os.path.join("target", "release", "gearsim"))
    args = ap.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "export.json")
        subprocess.run([args.gearsim, "export", "--case", args.case, "--omega", str(args.omega), "--periods",
                        str(args.periods), "--out", path], check=True)
        with open(path) as f:
            doc = json.load(f)
    ref = doc["reference_run"]
    make_rhs, counter, m = build_model(doc)
    rhs = make_rhs(ref["omega"])
    y0 = np.array(ref["start_state"])
    times = np.array(ref["section_times"])
    t_end = 2 * args.periods * TAU / ref["omega"]
    tol = doc["solver"]
    started = time.perf_counter()
    sol = solve_ivp(rhs, (0.0, t_end), y0, method="RK45", rtol=tol["rtol"], atol=tol["atol"], t_eval=times)
    seconds = time.perf_counter() - started
    if not sol.success:
        print(f"solve_ivp failed: {sol.message}")
        sys.exit(1)
    u_py, du_py = sol.y[0], sol.y[m]
    u_rs, du_rs = np.array(ref["u_I"]), np.array(ref["du_I"])
    scale = max(np.ptp(u_rs), 1e-12)
    diff = np.abs(u_py - u_rs)
    print(f"case {doc['case']}, Omega_I = {ref['omega']}, {args.periods} + {args.periods} T_I, rtol {tol['rtol']}, "
          f"atol {tol['atol']}; Rust regime: {ref['regime']}")
    print(f"{'':12} {'wall [s]':>10} {'RHS calls':>12} {'RHS/s':>12}")
    print(f"{'Rust':12} {ref['wall_seconds']:>10.3f} {ref['rhs_calls']:>12d} {ref['rhs_calls'] / ref['wall_seconds']:>12.3e}")
    print(f"{'SciPy RK45':12} {seconds:>10.3f} {counter['rhs']:>12d} {counter['rhs'] / seconds:>12.3e}")
    print(f"ratio SciPy / Rust wall time: {seconds / ref['wall_seconds']:.1f}x")
    print(f"Poincare samples u_I(nT), n = {args.periods + 1}..{2 * args.periods}: max |diff| = {diff.max():.3e}, "
          f"RMS = {math.sqrt(float(np.mean(diff ** 2))):.3e}, spread of u_I = {scale:.3e}; "
          f"max |diff du_I| = {np.abs(du_py - du_rs).max():.3e}")


if __name__ == "__main__":
    main()

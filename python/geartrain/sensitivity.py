"""``python -m geartrain.sensitivity --out DIR``: Morris screening (SALib) of the paper's regime boundaries and of the
jump location of cases A and B to the uncertain inputs of :data:`geartrain.fidelity.INPUTS` (TE amplitude, damping
ratio, backlash, damping mass, foundation convention, friction law, thermal mode, inertia reading of Table 1).

Each Morris point is one Ω_I sweep (a task of a dask study in DIR/<case>/, resumable). Outputs: DIR/morris.csv and
DIR/sensitivity.md (μ*, σ, μ of every input for every boundary and the jump; which input moves which boundary most)
and DIR/morris.png (μ*–σ per output). A boundary without a counterpart in a run (the sweep shows no such regime
change) is filled with the median of the runs that have it, and the count is reported.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from typing import Any

import numpy as np
import pandas as pd

import geartrain

from . import fidelity
from .spec import SpecError
from .studies_cli import add_window_options, make_study, run_command, run_study, window_of


def problem(case: str) -> tuple[dict[str, Any], list[fidelity.UncertainInput]]:
    inputs = [i for i in fidelity.INPUTS if case in i.cases]
    return {"num_vars": len(inputs), "names": [i.name for i in inputs], "bounds": [[0.0, 1.0]] * len(inputs)}, inputs


def outputs_of(points: pd.DataFrame, case: str, n_sweeps: int) -> tuple[list[str], np.ndarray]:
    """Per sweep: every paper boundary of ``case`` and the jump (NaN where absent)."""
    names = fidelity.boundary_names(case) + ["jump"]
    y = np.full((n_sweeps, len(names)), np.nan)
    for sweep, group in points.groupby("sweep"):
        g = group.sort_values("omega")
        v = fidelity.judge(g["omega"].tolist(), g["regime"].tolist(), case)
        row = [np.nan if b is None else b for b in v.boundaries] + [np.nan if v.jump is None else v.jump]
        y[int(sweep)] = row
    return names, y


def screen(case: str, out: str, client, r: int, seed: int, omegas, window, progress: bool) -> pd.DataFrame:
    from SALib.analyze import morris as morris_analyze
    from SALib.sample import morris as morris_sample

    prob, inputs = problem(case)
    x = morris_sample.sample(prob, r, num_levels=4, seed=seed)
    designs = [fidelity.values_for(case, row, inputs) for row in x]
    base = geartrain.case_params(case)
    study = make_study(f"Morris screening, case {case}", base, designs, omegas, window)
    summary = run_study(study, os.path.join(out, f"case_{case}"), client, progress=progress)
    points = pd.read_parquet(os.path.join(out, f"case_{case}", "points.parquet"))
    names, y = outputs_of(points, case, len(designs))
    rows = []
    for j, name in enumerate(names):
        col = y[:, j]
        missing = int(np.isnan(col).sum())
        if missing == len(col):
            for i in inputs:
                rows.append({"case": case, "output": name, "input": i.name, "mu_star": np.nan, "sigma": np.nan,
                             "mu": np.nan, "missing_runs": missing, "runs": len(col)})
            continue
        filled = np.where(np.isnan(col), np.nanmedian(col), col)
        res = morris_analyze.analyze(prob, x, filled, num_levels=4, seed=seed)
        for k, i in enumerate(inputs):
            rows.append({"case": case, "output": name, "input": i.name, "mu_star": float(res["mu_star"][k]),
                         "sigma": float(res["sigma"][k]), "mu": float(res["mu"][k]),
                         "missing_runs": missing, "runs": len(col)})
    frame = pd.DataFrame(rows)
    frame.attrs["cpu_seconds"] = summary["cpu_seconds_of_tasks"]
    np.savetxt(os.path.join(out, f"case_{case}", "morris_outputs.csv"), y, delimiter=",",
               header=",".join(names), comments="")
    return frame


def plot(table: pd.DataFrame, path: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    groups = list(table.groupby(["case", "output"], sort=False))
    cols = 4
    rows = math.ceil(len(groups) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.4 * rows), dpi=110, squeeze=False)
    inputs = list(dict.fromkeys(table["input"]))
    colours = {n: plt.cm.tab10(i % 10) for i, n in enumerate(inputs)}
    for ax, ((case, output), g) in zip(axes.flat, groups):
        for _, row in g.iterrows():
            if not np.isnan(row["mu_star"]):
                ax.scatter(row["mu_star"], row["sigma"], color=colours[row["input"]], s=30)
                ax.annotate(row["input"], (row["mu_star"], row["sigma"]), fontsize=6, xytext=(2, 2),
                            textcoords="offset points")
        lim = max(g["mu_star"].max(), g["sigma"].max(), 1e-3) * 1.15
        if np.isfinite(lim):
            ax.plot([0, lim], [0, lim], color="#bbbbbb", linewidth=0.6)
            ax.set_xlim(0, lim)
            ax.set_ylim(0, lim)
        missing = int(g["missing_runs"].iloc[0])
        ax.set_title(f"case {case}: {output}" + (f" ({missing} filled)" if missing else ""), fontsize=8)
        ax.set_xlabel("mu* [Omega_I]", fontsize=7)
        ax.set_ylabel("sigma [Omega_I]", fontsize=7)
        ax.tick_params(labelsize=6)
    for ax in list(axes.flat)[len(groups):]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def report(table: pd.DataFrame, args: argparse.Namespace, omegas, cpu: dict[str, float]) -> str:
    lines = [
        "# Morris screening of the regime boundaries and the jump\n",
        f"Generated by `python -m geartrain.sensitivity --out {args.out} --trajectories {args.trajectories} "
        f"--omega-start {args.omega_start} --omega-stop {args.omega_stop} --omega-step {args.omega_step} "
        f"--transient-periods {args.transient_periods} --periods {args.periods} --seed {args.seed}`: "
        f"{args.trajectories} Morris trajectories (4 levels) per case, each point one upward sweep over "
        f"{len(omegas)} Omega_I values {omegas[0]:.2f} … {omegas[-1]:.2f}. CPU time of the sweeps: "
        + ", ".join(f"case {c} {s:.0f} s" for c, s in cpu.items()) + ".\n",
        "Inputs (x in [0, 1] → value): " + "; ".join(
            f"{i.name} `{i.parameter}` " + (f"{i.low} … {i.high}" if i.levels is None else " / ".join(map(str, i.levels)))
            for i in fidelity.INPUTS) + " (two-level inputs: x < 0.5 the first). The thermal mode does not exist in "
        "case A (no flash temperature).\n",
        "μ* = mean |elementary effect| [Omega_I] (how far the input moves the boundary over its range), σ = spread "
        "of the effects (interactions, non-linearity), μ = signed mean (+ moves the boundary up).\n",
    ]
    for case, g in table.groupby("case", sort=False):
        lines.append(f"## Case {case}\n")
        lines.append("| output | strongest input (μ*) | second | " + " | ".join(dict.fromkeys(g["input"])) + " |")
        lines.append("|---|---|---|" + "---|" * g["input"].nunique())
        for output, o in g.groupby("output", sort=False):
            o = o.set_index("input")
            ranked = o["mu_star"].sort_values(ascending=False)
            missing = int(o["missing_runs"].iloc[0])
            name = output + (f" ({missing}/{int(o['runs'].iloc[0])} runs filled)" if missing else "")
            cell = lambda i: "n/a" if np.isnan(o.loc[i, "mu_star"]) else (
                f"{o.loc[i, 'mu_star']:.3f} / {o.loc[i, 'sigma']:.3f} ({o.loc[i, 'mu']:+.3f})")
            top = [f"{k} {v:.3f}" for k, v in ranked.dropna().items()][:2] + ["", ""]
            lines.append(f"| {name} | {top[0]} | {top[1]} | " + " | ".join(cell(i) for i in o.index) + " |")
        lines.append("\nCells: μ* / σ (μ).\n")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m geartrain.sensitivity", description=__doc__.split("\n\n")[0])
    add_window_options(parser, step=0.05, transient=100, periods=400)
    parser.add_argument("--trajectories", type=int, default=3, help="Morris trajectories per case")
    parser.add_argument("--cases", default="A,B")
    parser.add_argument("--seed", type=int, default=12)
    args = parser.parse_args(argv)
    try:
        omegas, window = window_of(args)
        cases = [c.strip().upper() for c in args.cases.split(",")]
        for c in cases:
            geartrain.case_params(c)
        if args.trajectories < 2:
            raise SpecError(f"--trajectories = {args.trajectories} is outside the allowed range >= 2")
    except (SpecError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2

    def body(client) -> None:
        frames, cpu = [], {}
        for case in cases:
            f = screen(case, args.out, client, args.trajectories, args.seed, omegas, window, not args.no_progress)
            cpu[case] = f.attrs["cpu_seconds"]
            frames.append(f)
        table = pd.concat(frames, ignore_index=True)
        table.to_csv(os.path.join(args.out, "morris.csv"), index=False)
        plot(table, os.path.join(args.out, "morris.png"))
        with open(os.path.join(args.out, "sensitivity.md"), "w", encoding="utf-8") as f:
            f.write(report(table, args, omegas, cpu))
        with open(os.path.join(args.out, "sensitivity.json"), "w", encoding="utf-8") as f:
            json.dump({"cpu_seconds": cpu, "omegas": len(omegas)}, f)
        print(f"sensitivity: {args.out}/sensitivity.md, morris.png", file=sys.stderr)

    return run_command(args, body)


if __name__ == "__main__":
    sys.exit(main())

"""``python -m geartrain.calibrate --out DIR``: the fidelity calibration. Searches the uncertain inputs
(:data:`geartrain.fidelity.INPUTS`) for the set that minimises the boundary error of case A against the paper, then
judges that set on what the search never saw: the boundaries of cases B and C and the paper's observations at
single Omega_I (state and spectral lines of Figs 7 and 12). DIR/calibration.md reports the default and the
calibrated set side by side, with the verdict whether the held-out figures improve; the defaults of the model are
never changed by this command.

Search: the case-A points of a Morris screening (``--screening DIR`` of :mod:`geartrain.sensitivity`) and the
default set, then rounds of a coordinate search around the best set (each continuous input one step up and down,
each two-level input switched). Objective: the mean |ours − paper| over all paper boundaries of case A, a boundary
without counterpart counting as 0.5.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from typing import Any

import numpy as np
import pandas as pd

import geartrain

from . import fidelity
from .spec import SpecError
from .studies_cli import add_window_options, make_study, run_command, run_study, window_of

MISSING_BOUNDARY = 0.5

# The paper's single-point observations are geartrain.paper_observations (the table `gearsim reproduce` judges
# too). The sidebands f_I ± f_d need reproduce's longer companion window, so they are left out here.
SIDEBANDS = ("f_I-f_d", "f_I+f_d")
OBSERVED_CASES = ("B", "C")

STEPS = {"te_scale": 0.125, "operating.damping_ratio": 0.01, "backlash_scale": 0.25}


def objective(v: fidelity.Verdict) -> float:
    errors = [MISSING_BOUNDARY if s is None else abs(s - r) for s, r in zip(v.boundaries, v.references)]
    return float(np.mean(errors))


def verdicts(out: str, name: str, case: str, designs: list[dict[str, Any]], omegas, window, client, progress):
    base = geartrain.case_params(case)
    study = make_study(name, base, designs, omegas, window)
    folder = os.path.join(out, name)
    summary = run_study(study, folder, client, progress=progress)
    points = pd.read_parquet(os.path.join(folder, "points.parquet"))
    result = []
    for i in range(len(designs)):
        g = points[points["sweep"] == i].sort_values("omega")
        result.append(fidelity.judge(g["omega"].tolist(), g["regime"].tolist(), case))
    return result, summary["cpu_seconds_of_tasks"]


def screened(folder: str, omegas, window) -> list[tuple[float, dict[str, Any], fidelity.Verdict]]:
    """The case-A sweeps of a screening folder, judged (they must have the same Omega_I values and window)."""
    with open(os.path.join(folder, "case_A", "study.json"), encoding="utf-8") as f:
        spec = json.load(f)["spec"]
    if spec["omega"] != omegas or spec["window"] != window.__dict__:
        raise SpecError(f"--screening {folder}: its Omega_I values or window differ from this calibration's")
    points = pd.read_parquet(os.path.join(folder, "case_A", "points.parquet"))
    out = []
    for i, design in enumerate(spec["designs"]):
        g = points[points["sweep"] == i].sort_values("omega")
        v = fidelity.judge(g["omega"].tolist(), g["regime"].tolist(), "A")
        out.append((objective(v), design, v))
    return out


def neighbours(best: dict[str, Any]) -> list[dict[str, Any]]:
    out = []
    for i in fidelity.INPUTS:
        if "A" not in i.cases:
            continue
        if i.levels is None:
            for sign in (-1, 1):
                v = round(best[i.parameter] + sign * STEPS[i.parameter], 6)
                if i.low <= v <= i.high:
                    out.append({**best, i.parameter: v})
        else:
            other = [lv for lv in i.levels if lv != best[i.parameter]][0]
            out.append({**best, i.parameter: other})
    return out


def observations(client, values: dict[str, Any], transient: int, periods: int) -> list[dict[str, Any]]:
    """The paper's single-point observations of cases B and C with the study parameters ``values``, each point
    a task on the cluster."""
    from . import study_params

    jobs = []
    for case in OBSERVED_CASES:
        params = study_params.with_values(geartrain.case_params(case), values)
        for row in geartrain.paper_observations(case):
            omega, state = row["omega"], row["regime"]
            lines = [label for label in row["lines"] if label not in SIDEBANDS]
            future = client.submit(geartrain.run_point, params, omega, transient_periods=transient, periods=periods,
                                   pure=False)
            jobs.append((case, omega, state, lines, future))
    result = []
    for case, omega, state, lines, future in jobs:
        r = future.result()
        present = {line["label"]: line["present"] for line in r["lines"]}
        result.append({"case": case, "omega": omega, "paper": state, "ours": r["family"],
                       "state_ok": r["family"] == state, "lines": lines,
                       "lines_ok": all(present.get(lab, False) for lab in lines)})
    return result


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m geartrain.calibrate", description=__doc__.split("\n\n")[0])
    add_window_options(parser, step=0.05, transient=50, periods=400)
    parser.add_argument("--screening", help="a geartrain.sensitivity folder whose case-A runs seed the search")
    parser.add_argument("--rounds", type=int, default=1, help="rounds of the coordinate search")
    parser.add_argument("--comparison", help="a comparison.md of `gearsim reproduce` (e.g. results/paper/"
                        "comparison.md) that gets the calibration's summary as its own section, replaced on a rerun")
    args = parser.parse_args(argv)
    try:
        omegas, window = window_of(args)
        if args.rounds < 0:
            raise SpecError(f"--rounds = {args.rounds} is outside the allowed range >= 0")
        if args.comparison and not os.path.isfile(args.comparison):
            raise SpecError(f"--comparison {args.comparison}: no such file (run `gearsim reproduce` first)")
    except SpecError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2

    def body(client) -> None:
        progress = not args.no_progress
        default = fidelity.default_values("A")
        v, cpu_total = verdicts(args.out, "search_0", "A", [default], omegas, window, client, progress)
        evaluated: list[tuple[float, dict[str, Any], fidelity.Verdict]] = [(objective(v[0]), default, v[0])]
        if args.screening:
            evaluated += screened(args.screening, omegas, window)
        for r in range(args.rounds):
            best = min(evaluated, key=lambda e: e[0])[1]
            seen = [json.dumps(e[1], sort_keys=True) for e in evaluated]
            new = [n for n in neighbours(best) if json.dumps(n, sort_keys=True) not in seen]
            if not new:
                break
            v, cpu = verdicts(args.out, f"search_{r + 1}", "A", new, omegas, window, client, progress)
            cpu_total += cpu
            evaluated += [(objective(x), c, x) for c, x in zip(new, v)]
        evaluated.sort(key=lambda e: e[0])
        best_obj, best, best_a = evaluated[0]
        default_obj, _, default_a = next(e for e in evaluated if e[1] == default)
        held = {}
        for case in ("B", "C"):
            designs = [{**fidelity.default_values(case)}, {**best, "options.thermal_mode": "m1"}]
            v, cpu = verdicts(args.out, f"heldout_{case}", case, designs, omegas, window, client, progress)
            cpu_total += cpu
            held[case] = v
        obs = {name: observations(client, vals, window.transient_periods, window.periods)
               for name, vals in (("default", {}), ("calibrated", best))}
        write_report(args, omegas, evaluated, default_a, best_a, default_obj, best_obj, best, held, obs, cpu_total)

    return run_command(args, body)


def plot(rows, path: str) -> None:
    """Boundary positions per case: the paper's, the default set's and the calibrated set's."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9, 3.6), dpi=120)
    for k, (case, default, best) in enumerate(rows):
        for dy, verdict, colour, label in ((-0.2, None, "black", "paper"), (0.0, default, "#1f77b4", "default"),
                                           (0.2, best, "#d62728", "calibrated")):
            xs = default.references if verdict is None else [s for s in verdict.boundaries if s is not None]
            ax.scatter(xs, [k + dy] * len(xs), color=colour, marker="|", s=200,
                       label=label if k == 0 else None)
    ax.set_yticks(range(len(rows)), [f"case {r[0]}" for r in rows])
    ax.set_xlabel("Omega_I of the regime boundaries")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    ax.set_title("Regime boundaries: paper, default set, calibrated set (case A searched, B and C held out)")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def write_report(args, omegas, evaluated, default_a, best_a, default_obj, best_obj, best, held, obs, cpu) -> None:
    f = fidelity.fmt
    held_default = {c: objective(v[0]) for c, v in held.items()}
    held_best = {c: objective(v[1]) for c, v in held.items()}
    score = {k: sum(r["state_ok"] + r["lines_ok"] for r in rows) for k, rows in obs.items()}
    improves = (sum(held_best.values()) < sum(held_default.values())
                and all(held_best[c] <= held_default[c] for c in held) and score["calibrated"] >= score["default"])
    lines = [
        "# Fidelity calibration: case A searched, cases B and C and the single-point observations held out\n",
        f"Generated by `python -m geartrain.calibrate --out {args.out}"
        + (f" --screening {args.screening}" if args.screening else "")
        + f" --rounds {args.rounds} --omega-start {args.omega_start} --omega-stop {args.omega_stop} "
        f"--omega-step {args.omega_step} --transient-periods {args.transient_periods} --periods {args.periods}`: "
        f"{len(evaluated)} case-A sweeps searched over {len(omegas)} Omega_I values {omegas[0]:.2f} … {omegas[-1]:.2f}; "
        f"CPU time of all sweeps {cpu:.0f} s. Objective: mean |ours − paper| over every paper boundary, "
        f"{MISSING_BOUNDARY} for a boundary without counterpart (the mean error of `comparison.md` counts only "
        "aligned boundaries and is given beside it).\n",
        "| set | values |\n|---|---|",
        "| default | " + ", ".join(f"{k} = {v}" for k, v in fidelity.default_values("A").items()) + " |",
        "| calibrated (best on case A) | " + ", ".join(f"{k} = {v}" for k, v in best.items()) + " |\n",
        "| case | role | objective default | objective calibrated | mean error (aligned) default | calibrated | jump default | calibrated |",
        "|---|---|---|---|---|---|---|---|",
        f"| A | searched | {default_obj:.3f} | {best_obj:.3f} | {f(default_a.mean_abs_error)} | {f(best_a.mean_abs_error)} | {f(default_a.jump)} | {f(best_a.jump)} |",
    ]
    for c, v in held.items():
        lines.append(f"| {c} | held out | {held_default[c]:.3f} | {held_best[c]:.3f} | {f(v[0].mean_abs_error)} | "
                     f"{f(v[1].mean_abs_error)} | {f(v[0].jump)} | {f(v[1].jump)} |")
    lines.append("\nBoundaries (ours − paper; – no counterpart):\n")
    names = {c: fidelity.boundary_names(c) for c in ("A", "B", "C")}
    for c, (d, b) in [("A", (default_a, best_a))] + [(c, (v[0], v[1])) for c, v in held.items()]:
        lines.append(f"| case {c} | " + " | ".join(names[c]) + " |")
        lines.append("|---|" + "---|" * len(names[c]))
        for label, verdict in (("default", d), ("calibrated", b)):
            cells = ["–" if s is None else f"{s - r:+.3f}" for s, r in zip(verdict.boundaries, verdict.references)]
            lines.append(f"| {label} | " + " | ".join(cells) + " |")
        lines.append("")
    lines.append("Single-point observations (paper state; listed lines present), held out:\n")
    lines.append("| case | Omega_I | paper | default | calibrated | lines default | lines calibrated |\n|---|---|---|---|---|---|---|")
    for d, b in zip(obs["default"], obs["calibrated"]):
        lines.append(f"| {d['case']} | {d['omega']} | {d['paper']} | {d['ours']} | {b['ours']} | "
                     f"{'yes' if d['lines_ok'] else 'no'} | {'yes' if b['lines_ok'] else 'no'} |")
    lines.append(f"\nMatches (state + lines): default {score['default']}, calibrated {score['calibrated']} of "
                 f"{2 * len(obs['default'])}.\n")
    lines.append("**Verdict: the held-out figures " + ("improve" if improves else "do not improve") +
                 "** with the calibrated set (rule: the sum of the held-out objectives falls, neither case gets worse, "
                 "and the observations match no worse). The model's defaults are not changed by this command.\n")
    lines.append("Best ten case-A sets:\n\n| objective | values |\n|---|---|")
    for o, vals, _ in evaluated[:10]:
        lines.append(f"| {o:.3f} | " + ", ".join(f"{k} = {v}" for k, v in vals.items()) + " |")
    lines.append("\nFigure: calibration.png (boundary positions of cases A, B, C: paper, default, calibrated).")
    plot([("A", default_a, best_a)] + [(c, v[0], v[1]) for c, v in held.items()],
         os.path.join(args.out, "calibration.png"))
    with open(os.path.join(args.out, "calibration.md"), "w", encoding="utf-8") as fh:
        fh.write("\n".join(lines) + "\n")
    with open(os.path.join(args.out, "calibration.json"), "w", encoding="utf-8") as fh:
        json.dump({"best": best, "objective_a": {"default": default_obj, "calibrated": best_obj},
                   "held_out": {"default": held_default, "calibrated": held_best}, "observations": score,
                   "improves": improves, "cpu_seconds": cpu}, fh, indent=2, default=str)
    if args.comparison:
        summary = lines[2:lines.index("\nBoundaries (ours − paper; – no counterpart):\n")]
        verdict = next(x for x in lines if x.startswith("**Verdict"))
        add_section(args.comparison, ["## Fidelity calibration (python -m geartrain.calibrate)\n",
                                      lines[1], *summary, "", verdict,
                                      f"The whole report: {os.path.join(args.out, 'calibration.md')}."])
    print(f"calibration: {args.out}/calibration.md (held-out {'improves' if improves else 'does not improve'})",
          file=sys.stderr)


CALIBRATION_BEGIN = "<!-- calibration: begin -->"
CALIBRATION_END = "<!-- calibration: end -->"


def add_section(path: str, section: list[str], begin: str = CALIBRATION_BEGIN, end: str = CALIBRATION_END) -> None:
    """Puts ``section`` between the markers ``begin`` and ``end`` of ``path`` (the calibration's unless given),
    replacing the section an earlier run put there."""
    with open(path, encoding="utf-8") as fh:
        text = fh.read()
    if begin in text and end in text:
        head, rest = text.split(begin, 1)
        tail = rest.split(end, 1)[1]
    else:
        head, tail = text.rstrip("\n") + "\n\n", "\n"
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(head + begin + "\n" + "\n".join(section) + "\n" + end + tail)


if __name__ == "__main__":
    sys.exit(main())

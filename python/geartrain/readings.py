"""``python -m geartrain.readings --out DIR``: the fidelity study of the readings of the lost equations (MODEL.md
§4.9, §13): the phase ψ of the transmission error (``te_phase``), the damping ratio ζ, the damping form, the
stiffness amplitude and the friction window, searched on case A alone and judged on what the search never saw.

1. Case A at the paper's step (Ω_I 0.01:2.5:0.01, 400 + 400 periods, the short-first transient and two segments:
   the defaults of ``gearsim bifurcation`` on two cores): the named ``te_phase`` readings first (``pair_entry``,
   the default, ``shared``, ``loaded_ste``), then ``--samples`` readings of a seeded, shifted Halton sequence over
   ψ ∈ [−π, π] on every mesh, ζ ∈ [0.04, 0.10] and the three two-level switches (a level for each half of its
   axis).
2. The best ``--held-out`` readings of case A (objective of :mod:`geartrain.calibrate`: the mean |ours − paper|
   over every paper boundary, 0.5 for one without counterpart) and the default run unchanged on cases B and C and
   on the single-point observations of Figs 7 and 12 (MODEL.md §7).
3. The verdict: a reading could replace the default only if every held-out case improves too (the rule of
   :mod:`geartrain.calibrate`) and it keeps its objective at or below the default's under :data:`CHECKS` (the
   held-out cases with the full transient, every case at the paper's ζ = 0.07); the command never changes a
   default. The claims of why the rest cannot be
   closed are evaluated on the measured table (:func:`claims`).

DIR/readings.md holds the tables, DIR/readings.json the figures; ``--comparison FILE`` puts the tables into FILE
(e.g. results/paper/comparison.md) between the readings markers, replacing an earlier run's. Every sweep is a
study folder of :mod:`geartrain.study` (DIR/case_A/NNN, DIR/heldout_B/NNN, … by reading number), so a rerun
resumes and reuses every finished sweep, also with more ``--samples`` (a prefix of the sequence is kept).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import sys
from typing import Any, Sequence

import numpy as np
import pandas as pd

import geartrain

from . import calibrate, fidelity
from .spec import SpecError
from .studies_cli import make_study, run_command, run_study
from .tasks import Window

#: The named te_phase readings, searched first (the default first).
NAMED = ("pair_entry", "shared", "loaded_ste")

#: The inputs of the space-filling design, each with the default reading (MODEL.md §4.9, §9).
DESIGN: tuple[fidelity.UncertainInput, ...] = (
    fidelity.UncertainInput("TE phase ψ [rad]", "te_phase", -math.pi, math.pi, default="pair_entry"),
    fidelity.UncertainInput("damping ratio ζ", "operating.damping_ratio", 0.04, 0.10, default=0.07),
    fidelity.UncertainInput("damping form", "options.damping_form", levels=("constant", "stiffness_proportional"),
                            default="constant"),
    fidelity.UncertainInput("stiffness amplitude", "options.stiffness_amplitude",
                            levels=("first_harmonic", "half_peak_to_peak"), default="first_harmonic"),
    fidelity.UncertainInput("friction window", "options.friction_window", levels=("pair_entry", "pitch_centred"),
                            default="pair_entry"),
)

#: The paper's first chaos window (MODEL.md §7, case A; B and C 0.57–0.70).
CHAOS_WINDOW = (0.56, 0.70)
#: What "closed" means: every case's mean boundary error at most this, with a chaotic set inside the window.
TARGET = 0.03
BEGIN = "<!-- readings: begin -->"
END = "<!-- readings: end -->"


PRIMES = (2, 3, 5, 7, 11, 13, 17, 19, 23, 29)


def halton(n: int, dims: int, seed: int) -> np.ndarray:
    """The first n points of the Halton sequence in [0, 1)^dims (radical inverses of 0, 1, … in the first
    ``dims`` primes), shifted modulo 1 by a random vector from ``numpy.random.default_rng(seed)`` (Cranley–
    Patterson). Each prefix is itself space-filling, so a shorter run is the start of a longer one: along the
    base-b axis the first b^k points fill the b^k strata one each."""
    if dims > len(PRIMES):
        raise ValueError(f"dims = {dims} is outside the allowed range 1 ..= {len(PRIMES)}")
    out = np.zeros((n, dims))
    for d, b in enumerate(PRIMES[:dims]):
        for i in range(n):
            f, k, x = 1.0, i, 0.0
            while k > 0:
                f /= b
                x += f * (k % b)
                k //= b
            out[i, d] = x
    shift = np.random.default_rng(seed).random(dims)
    return (out + shift) % 1.0


def design(samples: int, seed: int) -> list[dict[str, Any]]:
    """The named readings (others at their defaults), then the Halton readings."""
    defaults = {i.parameter: i.default for i in DESIGN}
    named = [{**defaults, "te_phase": name} for name in NAMED]
    lhs = [{i.parameter: i.value(float(x)) for i, x in zip(DESIGN, row)}
           for row in halton(samples, len(DESIGN), seed)]
    return named + lhs


def label(values: dict[str, Any]) -> str:
    """A short name of a reading: ψ or the te_phase name, ζ and the non-default levels."""
    psi = values["te_phase"]
    parts = [psi if isinstance(psi, str) else f"ψ {psi:+.3f}", f"ζ {values['operating.damping_ratio']:.3f}"]
    for i in DESIGN[2:]:
        if values[i.parameter] != i.default:
            parts.append(values[i.parameter])
    return ", ".join(parts)


def window_points(points: pd.DataFrame, column: str, value: str) -> bool:
    """Whether a point inside the paper's first chaos window has ``column`` == ``value``."""
    inside = points[(points["omega"] >= CHAOS_WINDOW[0] - 1e-9) & (points["omega"] <= CHAOS_WINDOW[1] + 1e-9)]
    return bool((inside[column] == value).any())


def high_boundary(v: fidelity.Verdict) -> float | None:
    """Our boundary aligned with the paper's last one (2T-QP → QP: A 1.88, B 1.85, C 1.86)."""
    k = int(np.argmax(v.references))
    return v.boundaries[k]


def judged(out: str, case: str, runs: Sequence[tuple[int, dict[str, Any]]], omegas, window, client, progress,
           stage: str | None = None) -> list[dict[str, Any]]:
    """Runs (or resumes) the sweep of case ``case`` of every (reading number, values) in ``runs``, each its own
    study folder DIR/<stage>/NNN (stage: case_A or heldout_<case> unless given); returns per reading: the verdict,
    objective, high boundary, chaos / scattered flags, cost."""
    stage = stage or ("case_A" if case == "A" else f"heldout_{case}")
    rows = []
    for i, values in runs:
        study = make_study(f"{stage}_{i:03d}", geartrain.case_params(case), [values], omegas, window)
        folder = os.path.join(out, stage, f"{i:03d}")
        run_study(study, folder, client, progress=progress)
        g = pd.read_parquet(os.path.join(folder, "points.parquet")).sort_values("omega")
        v = fidelity.judge(g["omega"].tolist(), g["regime"].tolist(), case)
        rows.append({"verdict": v, "objective": calibrate.objective(v), "high": high_boundary(v),
                     "chaos": window_points(g, "family", "chaotic"), "scattered": window_points(g, "shape", "scattered"),
                     "rhs_calls": int(g["rhs_calls"].sum()),
                     "cpu": float(g.drop_duplicates("task")["task_cpu_seconds"].sum())})
    return rows


#: The checks a reading that passes the held-out rule must also pass: the held-out cases with the full transient
#: (the check that overturned `shared`, MODEL.md §13) and every case at the paper's stated ζ = 0.07 (MODEL.md §7).
CHECKS = (("full transient", "full", {}), ("ζ = 0.07 (the paper's)", "auto", {"operating.damping_ratio": 0.07}))


def robustness(out: str, i: int, values: dict[str, Any], omegas, window: Window, client, progress):
    """(check, case, row) of reading ``i`` under :data:`CHECKS` (B, C with the full transient; A, B, C at ζ = 0.07,
    skipped when the reading already has it)."""
    result = []
    for name, transient, change in CHECKS:
        changed = {**values, **change}
        if changed == values and transient == window.transient:
            continue
        w = dataclasses.replace(window, transient=transient)
        cases = ("B", "C") if not change else ("A", "B", "C")
        for case in cases:
            stage = f"check_{'full' if transient == 'full' else 'zeta'}_{case}"
            result.append((name, case, judged(out, case, [(i, changed)], omegas, w, client, progress, stage)[0]))
    return result


def claims(case_a: Sequence[dict[str, Any]], held: dict[str, Sequence[dict[str, Any]]], reference_jump: float,
           reference_high: float) -> list[tuple[str, bool, str]]:
    """The claims of the report, each (statement, holds, measured evidence), from the case-A rows (``verdict``,
    ``high``, ``chaos``, ``scattered``) and the held-out rows per case, case A's included (index-aligned lists)."""
    out = []
    window = [r for r in case_a if r["chaos"] or r["scattered"]]
    out.append((f"no case-A reading gives a chaotic or scattered point inside {CHAOS_WINDOW[0]:.2f}–{CHAOS_WINDOW[1]:.2f}",
                not window, f"{len(window)} of {len(case_a)} readings do"))
    both = [(r["verdict"].jump, r["high"]) for r in case_a if r["verdict"].jump is not None and r["high"] is not None]
    worst = [max(abs(j - reference_jump), abs(h - reference_high)) for j, h in both]
    best = min(worst) if worst else math.nan
    out.append((f"no case-A reading puts both the jump ({reference_jump}) and the 2T-QP → QP boundary "
                f"({reference_high}) within {TARGET}", bool(worst) and best > TARGET,
                f"the smallest of max(|jump error|, |2T→QP error|) over {len(both)} readings is {best:.3f}"))
    if len(both) >= 3:
        j, h = np.array(both).T
        r = float(np.corrcoef(j, h)[0, 1]) if np.std(j) > 0 and np.std(h) > 0 else math.nan
        out.append(("the jump and the 2T-QP → QP boundary move in opposite directions across the readings "
                    "(negative correlation)", bool(r < 0), f"Pearson r = {r:+.2f} over {len(both)} readings"))
    closed = [k for k in range(len(next(iter(held.values()), [])))
              if all(_mean(held[c][k]) <= TARGET for c in held)
              and all(held[c][k]["chaos"] or held[c][k]["scattered"] for c in held)]
    out.append((f"no held-out reading reaches a mean boundary error ≤ {TARGET} on {', '.join(held)} with a chaotic "
                "or scattered point in the first chaos window", not closed, f"{len(closed)} do"))
    return out


def main_effects(readings: Sequence[dict[str, Any]], rows: Sequence[dict[str, Any]]):
    """(input, level, rows) for every level of every design input: the two levels of a switch, ψ below / above 0,
    ζ below / above its default."""
    for i in DESIGN:
        if i.levels is None:
            split = 0.0 if i.parameter == "te_phase" else i.default
            tests = ((f"< {split:g}", lambda v, s=split: v < s), (f">= {split:g}", lambda v, s=split: v >= s))
        else:
            tests = tuple((lv, lambda v, lv=lv: v == lv) for lv in i.levels)
        for level, test in tests:
            yield i.name, level, [r for v, r in zip(readings, rows) if test(v[i.parameter])]


def _mean(row: dict[str, Any]) -> float:
    m = row["verdict"].mean_abs_error
    return math.inf if m is None else m


def improves(held: dict[str, Sequence[dict[str, Any]]], obs_score: Sequence[int], k: int) -> bool:
    """The rule of :mod:`geartrain.calibrate` for held-out reading ``k`` against the default (index 0): the sum of
    the held-out objectives falls, no case gets worse, the observations match no worse."""
    d = [held[c][0]["objective"] for c in held]
    b = [held[c][k]["objective"] for c in held]
    return sum(b) < sum(d) and all(x <= y for x, y in zip(b, d)) and obs_score[k] >= obs_score[0]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m geartrain.readings", description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", required=True, help="output folder (a rerun resumes it)")
    parser.add_argument("--samples", type=int, default=13,
                        help="Halton readings after the named three (16 case-A sweeps in all)")
    parser.add_argument("--seed", type=int, default=22, help="seed of the Halton sequence's shift")
    parser.add_argument("--held-out", type=int, default=3, help="best case-A readings run on B, C and the points")
    parser.add_argument("--omega-start", type=float, default=0.01)
    parser.add_argument("--omega-stop", type=float, default=2.5)
    parser.add_argument("--omega-step", type=float, default=0.01)
    parser.add_argument("--transient-periods", type=int, default=400)
    parser.add_argument("--periods", type=int, default=400)
    parser.add_argument("--segments", type=int, default=2, help="segments per sweep (gearsim bifurcation: one per core)")
    parser.add_argument("--comparison", help="a comparison.md of `gearsim reproduce` that gets the tables")
    parser.add_argument("--scheduler", help="address of an existing dask scheduler")
    parser.add_argument("--workers", type=int, help="LocalCluster workers (default: one per core)")
    parser.add_argument("--no-progress", action="store_true")
    args = parser.parse_args(argv)
    try:
        omegas = geartrain.omega_range(args.omega_start, args.omega_stop, args.omega_step, "--omega")
        for name, value, low in (("--samples", args.samples, 0), ("--held-out", args.held_out, 1),
                                 ("--segments", args.segments, 1), ("--periods", args.periods, 8),
                                 ("--transient-periods", args.transient_periods, 0)):
            if value < low:
                raise SpecError(f"{name} = {value} is outside the allowed range >= {low}")
        if not omegas or omegas[0] <= 0:
            raise SpecError(f"--omega-start = {args.omega_start} is outside the allowed range (0, inf)")
        if args.comparison and not os.path.isfile(args.comparison):
            raise SpecError(f"--comparison {args.comparison}: no such file (run `gearsim reproduce` first)")
    except (SpecError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    window = Window(args.transient_periods, args.periods, geartrain._native.DIVERGENCE_BOUND, "continuation_up",
                    args.segments, 3)

    def body(client) -> None:
        progress = not args.no_progress
        readings = design(args.samples, args.seed)
        case_a = judged(args.out, "A", list(enumerate(readings)), omegas, window, client, progress)
        order = sorted(range(len(readings)), key=lambda i: case_a[i]["objective"])
        best = [i for i in order if i != 0][: args.held_out]
        chosen = [0, *best]
        held = {c: judged(args.out, c, [(i, readings[i]) for i in chosen], omegas, window, client, progress)
                for c in ("B", "C")}
        obs = [calibrate.observations(client, readings[i], args.transient_periods, args.periods) for i in chosen]
        score = [sum(r["state_ok"] + r["lines_ok"] for r in rows) for rows in obs]
        checks = {chosen[k]: robustness(args.out, chosen[k], readings[chosen[k]], omegas, window, client, progress)
                  for k in range(1, len(chosen)) if improves(held, score, k)}
        if checks:  # the default under the same checks (the full transient; it has ζ = 0.07 already)
            checks = {0: robustness(args.out, 0, readings[0], omegas, window, client, progress), **checks}
        write_report(args, omegas, readings, case_a, chosen, held, obs, checks)

    return run_command(args, body)


def write_report(args, omegas, readings, case_a, chosen, held, obs, checks) -> None:
    f = fidelity.fmt
    refs = case_a[0]["verdict"].references
    ref_jump, ref_high = refs[0], max(refs)
    score = [sum(r["state_ok"] + r["lines_ok"] for r in rows) for rows in obs]
    verdicts = [improves(held, score, k) for k in range(len(chosen))]
    cpu = sum(r["cpu"] for r in case_a) + sum(r["cpu"] for rows in held.values() for r in rows)
    command = (f"python -m geartrain.readings --out {args.out} --samples {args.samples} --seed {args.seed} "
               f"--held-out {args.held_out} --omega-start {args.omega_start} --omega-stop {args.omega_stop} "
               f"--omega-step {args.omega_step} --transient-periods {args.transient_periods} --periods {args.periods} "
               f"--segments {args.segments}")
    lines = [
        "## The readings of the lost equations: case A searched, B, C and the single points held out\n",
        f"Generated by `{command}`: {len(readings)} case-A sweeps over {len(omegas)} Ω_I values "
        f"{omegas[0]:.2f} … {omegas[-1]:.2f} (the three named te_phase readings, then {args.samples} of a shifted "
        f"Halton sequence, seed {args.seed}, over ψ ∈ [−π, π] on every mesh, ζ ∈ [0.04, 0.10], damping_form, "
        f"stiffness_amplitude, friction_window); the best {args.held_out} of case A and the default unchanged on B "
        f"and C and on the observations of Figs 7 and 12; CPU time of all sweeps {cpu:.0f} s. Objective: mean "
        f"|ours − paper| over every paper boundary, {calibrate.MISSING_BOUNDARY} for one without counterpart; mean "
        "error: the aligned boundaries only (as comparison.md); 2T→QP: our boundary aligned with the paper's last "
        f"(A {ref_high}); chaos / scattered: a point inside {CHAOS_WINDOW[0]:.2f}–{CHAOS_WINDOW[1]:.2f} that the "
        "classifier calls chaotic / the map shape scattered.\n",
        "| # | reading | objective | mean error | with one-sided | jump | 2T→QP | chaos in 0.56–0.70 | scattered | intervals |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for rank, i in enumerate(sorted(range(len(readings)), key=lambda i: case_a[i]["objective"])):
        r, v = case_a[i], case_a[i]["verdict"]
        lines.append(f"| {i} | {label(readings[i])}{' (default)' if i == 0 else ''} | {r['objective']:.3f} | "
                     f"{f(v.mean_abs_error)} | {f(v.mean_abs_error_with_one_sided)} | {f(v.jump)} | {f(r['high'])} | "
                     f"{'yes' if r['chaos'] else 'no'} | {'yes' if r['scattered'] else 'no'} | {len(v.intervals)} |")
    lines += ["", "Held out (the same readings unchanged; mean error aligned, objective in brackets; matches: "
              "state + listed lines at the single points of Figs 7 and 12, of "
              f"{2 * len(obs[0])}):\n",
              "| # | reading | A | B | C | B jump | C jump | B 2T→QP | C 2T→QP | chaos B / C | matches | held out improves |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for k, i in enumerate(chosen):
        a, b, c = case_a[i], held["B"][k], held["C"][k]
        cell = lambda r: f"{f(r['verdict'].mean_abs_error)} ({r['objective']:.3f})"  # noqa: E731
        flag = lambda r: "yes" if r["chaos"] or r["scattered"] else "no"  # noqa: E731
        lines.append(f"| {i} | {label(readings[i])}{' (default)' if i == 0 else ''} | {cell(a)} | {cell(b)} | {cell(c)} | "
                     f"{f(b['verdict'].jump)} | {f(c['verdict'].jump)} | {f(b['high'])} | {f(c['high'])} | "
                     f"{flag(b)} / {flag(c)} | {score[k]} | {'—' if k == 0 else ('yes' if verdicts[k] else 'no')} |")
    lines += ["", "Single points (paper state → ours per reading):\n",
              "| case | Ω_I | paper | " + " | ".join(f"#{i}" for i in chosen) + " |",
              "|---|---|---|" + "---|" * len(chosen)]
    for n, row in enumerate(obs[0]):
        cells = [f"{o[n]['ours']}{'' if o[n]['lines_ok'] else ' (lines missing)'}" for o in obs]
        lines.append(f"| {row['case']} | {row['omega']} | {row['paper']} | " + " | ".join(cells) + " |")
    lines += ["", f"Main effects over the {len(readings) - len(NAMED)} Halton readings (means of case A per level; "
              "ψ split at 0 and ζ at 0.07):\n", "| input | level | readings | objective | jump | 2T→QP |",
              "|---|---|---|---|---|---|"]
    for name, level, rows in main_effects(readings[len(NAMED):], case_a[len(NAMED):]):
        mean = lambda xs: f(float(np.mean(xs))) if xs else "n/a"  # noqa: E731
        lines.append(f"| {name} | {level} | {len(rows)} | {mean([r['objective'] for r in rows])} | "
                     f"{mean([r['verdict'].jump for r in rows if r['verdict'].jump is not None])} | "
                     f"{mean([r['high'] for r in rows if r['high'] is not None])} |")
    measured = claims(case_a, {"A": [case_a[i] for i in chosen], **held}, ref_jump, ref_high)
    lines += ["", "Claims, evaluated on the tables above:\n"]
    lines += [f"* {'holds' if ok else 'does not hold'}: {text} ({evidence})." for text, ok, evidence in measured]
    if checks:
        lines += ["", "Checks of the readings that pass the held-out rule (mean error aligned, objective in brackets; "
                  "as searched: the reading's own objective without the check; default: the default's under the same "
                  "check):\n",
                  "| # | check | case | mean error | jump | 2T→QP | chaos / scattered in 0.56–0.70 | passes |",
                  "|---|---|---|---|---|---|---|---|"]
    robust = {}
    default_checked = {(name, case): r for name, case, r in checks.get(0, [])}
    for i, rows in checks.items():
        k = chosen.index(i)
        ok = True
        for name, case, r in rows:
            before = case_a[i] if case == "A" else held[case][k]
            reference = default_checked.get((name, case), case_a[0] if case == "A" else held[case][0])
            passes = r["objective"] <= reference["objective"]
            ok = ok and passes
            lines.append(f"| {i} | {name} | {case} | {f(r['verdict'].mean_abs_error)} ({r['objective']:.3f}; "
                         f"as searched {before['objective']:.3f}, default {reference['objective']:.3f}) | "
                         f"{f(r['verdict'].jump)} | {f(r['high'])} | {'yes' if r['chaos'] or r['scattered'] else 'no'} | "
                         f"{'yes' if passes else 'no'} |")
        robust[i] = ok
    winners = [chosen[k] for k in range(1, len(chosen)) if verdicts[k] and robust.get(chosen[k], False)]
    robust.pop(0, None)
    passing = [chosen[k] for k in range(1, len(chosen)) if verdicts[k]]
    lines += ["", "**Verdict: " + (f"reading(s) {', '.join(f'#{i}' for i in winners)} improve every held-out case and "
                                   "pass the checks" if winners else
                                   ("no reading improves every held-out case" if not passing else
                                    f"reading(s) {', '.join(f'#{i}' for i in passing)} improve every held-out case "
                                    "but fail a check") + "; the defaults stay")
              + "** (the command changes no default: a new default needs its own commit with re-recorded golden "
              "data).\n"]
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "readings.md"), "w", encoding="utf-8") as fh:
        fh.write("\n".join(lines) + "\n")
    with open(os.path.join(args.out, "readings.json"), "w", encoding="utf-8") as fh:
        json.dump({"readings": readings, "case_a": [_plain(r) for r in case_a], "held_out": chosen,
                   "checks": {i: [(n, c, _plain(r)) for n, c, r in rows] for i, rows in checks.items()},
                   "held": {c: [_plain(r) for r in rows] for c, rows in held.items()}, "matches": score,
                   "improves": verdicts, "claims": measured}, fh, indent=2, default=str)
    if args.comparison:
        calibrate.add_section(args.comparison, lines, BEGIN, END)
    print(f"readings: {args.out}/readings.md", file=sys.stderr)


def _plain(row: dict[str, Any]) -> dict[str, Any]:
    v = row["verdict"]
    return {**{k: x for k, x in row.items() if k != "verdict"}, "mean_abs_error": v.mean_abs_error,
            "mean_abs_error_with_one_sided": v.mean_abs_error_with_one_sided, "jump": v.jump,
            "boundaries": v.boundaries, "references": v.references, "intervals": len(v.intervals)}


if __name__ == "__main__":
    sys.exit(main())

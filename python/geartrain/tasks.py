"""One task of a distributed study: a contiguous segment of one Ω_I sweep, run under the study's sweep setting on
a worker (the Rust sweep with one segment), its points and Poincaré samples as two pandas tables.

Under continuation a segment after the first starts ``overlap`` points early, exactly like a segment of
``gearsim bifurcation``; those warm-up points are computed and dropped (``fixed_state`` has none). So a study whose sweeps are cut into the segments of
:func:`geartrain.segment_ranges` gives the points of ``gearsim bifurcation --segments N`` bit for bit.
"""

from __future__ import annotations

import dataclasses
import time
from typing import Any

import numpy as np
import pandas as pd

import geartrain


SWEEP_SETTINGS = ("continuation_up", "continuation_down", "fixed_state")
"""The sweep settings of :func:`geartrain.sweep` (``analysis::sweep_setting``), the default first."""


@dataclasses.dataclass(frozen=True)
class Window:
    """Periods and divergence bound of every point, the sweep setting and the segmentation."""

    transient_periods: int
    periods: int
    divergence_bound: float
    sweep: str
    segments: int
    overlap: int
    transient: str = "auto"


@dataclasses.dataclass(frozen=True)
class SegmentTask:
    """Points ``kept`` (Ω_I values) of sweep ``sweep``, run over ``run`` (ascending, warm-up points included)."""

    task_id: str
    sweep: int
    values: tuple[tuple[str, Any], ...]
    params: dict[str, Any]
    run: tuple[float, ...]
    kept: tuple[float, ...]
    window: Window


def segment_tasks(
    sweep_index: int, values: dict[str, Any], params: dict[str, Any], omegas: list[float], window: Window
) -> list[SegmentTask]:
    """The tasks of one sweep over the ascending ``omegas``, cut like the Rust sweep cuts its segments."""
    ordered = omegas[::-1] if window.sweep == "continuation_down" else omegas
    tasks = []
    for k, (start, end) in enumerate(geartrain.segment_ranges(omegas, window.segments, window.sweep)):
        warm_from = start if k == 0 or window.sweep == "fixed_state" else max(0, start - window.overlap)
        tasks.append(
            SegmentTask(
                task_id=f"sweep{sweep_index:05d}_seg{k:03d}",
                sweep=sweep_index,
                values=tuple(values.items()),
                params=params,
                run=tuple(sorted(ordered[warm_from:end])),
                kept=tuple(sorted(ordered[start:end])),
                window=window,
            )
        )
    return tasks


def _rows(task: SegmentTask, result: dict[str, Any] | None, reason: str | None, seconds: tuple[float, float]):
    kept = set(task.kept)
    points: list[dict[str, Any]] = []
    samples = {"sweep": [], "omega": [], "n": [], "u": []}
    base = {"sweep": task.sweep, "task": task.task_id, **dict(task.values)}
    wall, cpu = seconds
    if result is None:
        for w in task.kept:
            points.append(
                {**base, "omega": w, "regime": "failed", "family": "failed", "lyapunov": np.nan,
                 "locked_ratio": np.nan, "diverged_at": np.nan, "reason": reason, "rhs_calls": 0, "shape": None,
                 "shape_spread": np.nan, "shape_clusters": 0,
                 "u_min": np.nan, "u_max": np.nan, "u_mean": np.nan, "u_amplitude": np.nan, "n_samples": 0,
                 "task_seconds": wall, "task_cpu_seconds": cpu}
            )
    else:
        sample_omega = result["sample_omega"]
        sample_u = result["sample_u"]
        for i, w in enumerate(result["omega"]):
            w = float(w)
            if w not in kept:
                continue
            u = sample_u[sample_omega == w]
            points.append(
                {**base, "omega": w, "regime": result["regime"][i], "family": result["family"][i],
                 "lyapunov": float(result["lyapunov"][i]), "locked_ratio": float(result["locked_ratio"][i]),
                 "diverged_at": float(result["diverged_at"][i]), "reason": result["diverged_reason"][i],
                 "rhs_calls": int(result["rhs_calls"][i]), "shape": result["shape"][i],
                 "shape_spread": float(result["shape_spread"][i]),
                 "shape_clusters": int(result["shape_clusters"][i]),
                 "u_min": float(u.min()) if u.size else np.nan, "u_max": float(u.max()) if u.size else np.nan,
                 "u_mean": float(u.mean()) if u.size else np.nan,
                 "u_amplitude": float(0.5 * (u.max() - u.min())) if u.size else np.nan, "n_samples": int(u.size),
                 "task_seconds": wall, "task_cpu_seconds": cpu}
            )
            samples["sweep"].append(np.full(u.size, task.sweep, dtype=np.int64))
            samples["omega"].append(np.full(u.size, w))
            samples["n"].append(np.arange(u.size, dtype=np.int64))
            samples["u"].append(u)
    sample_frame = pd.DataFrame(
        {k: (np.concatenate(v) if v else np.array([], dtype=np.int64 if k in ("sweep", "n") else float))
         for k, v in samples.items()}
    )
    return pd.DataFrame(points), sample_frame


def run_segment(task: SegmentTask) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Runs ``task`` (on a worker). A failure of the model is recorded as rows of regime ``failed`` with the
    reason, not raised, so the study goes on."""
    wall0, cpu0 = time.perf_counter(), time.process_time()
    w = task.window
    try:
        result = geartrain.sweep(
            task.params,
            list(task.run),
            sweep=w.sweep,
            segments=1,
            transient_periods=w.transient_periods,
            periods=w.periods,
            divergence_bound=w.divergence_bound,
            transient=w.transient,
        )
        reason = None
    except Exception as e:  # noqa: BLE001 - the reason is the result
        result, reason = None, f"{type(e).__name__}: {e}"
    seconds = (time.perf_counter() - wall0, time.process_time() - cpu0)
    return _rows(task, result, reason, seconds)


def failed_rows(task: SegmentTask, reason: str) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The rows of a task that never returned (e.g. its worker died), recorded by the client."""
    return _rows(task, None, reason, (np.nan, np.nan))

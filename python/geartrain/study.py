"""``python -m geartrain.study SPEC.toml --out DIR``: a parameter study on ``dask.distributed``.

Each sweep of the study (one grid point or sample × the Ω_I values) is cut into contiguous Ω_I segments (one task
each), so warm-start continuation holds inside a segment. By default the study runs on a ``LocalCluster`` with one
single-threaded worker per core; ``--scheduler ADDRESS`` uses an existing cluster (dask-jobqueue, Kubernetes, …).

DIR/tasks/ keeps every finished task (two Parquet files, written atomically), so a rerun skips them: a study that was
stopped resumes. A point whose run failed is recorded (regime ``failed`` or ``diverged`` with its reason) and the
study goes on. At the end: DIR/points.parquet (one row per point: the study parameters, Ω_I, regime, Lyapunov
exponent, amplitudes of u_I(nT), the reason of a failure), DIR/samples.parquet (the Poincaré samples u_I(nT)),
DIR/summary.json and a regime map PNG per varied parameter (DIR/map_<parameter>.png: parameter × Ω_I).

Exit codes: 0 done (also with failed points: counted in summary.json and on stderr); 2 bad input — an unknown
parameter name, an out-of-range value, an empty range, an unreachable scheduler, an output folder that cannot be
written, a folder holding another study — reported before any work starts and with nothing written; 1 an internal
failure.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import sys
import time
from typing import Any, Callable

import pandas as pd

from . import maps
from .spec import SpecError, Study, load
from .tasks import SegmentTask, failed_rows, run_segment, segment_tasks


class Progress:
    """A one-line text progress bar on stderr (tasks and points done, elapsed time)."""

    def __init__(self, total_tasks: int, total_points: int, skipped_tasks: int, skipped_points: int, enabled: bool):
        self.total_tasks, self.total_points = total_tasks, total_points
        self.tasks, self.points = skipped_tasks, skipped_points
        self.started = time.perf_counter()
        self.enabled = enabled
        self.draw()

    def advance(self, points: int) -> None:
        self.tasks += 1
        self.points += points
        self.draw()

    def draw(self) -> None:
        if not self.enabled:
            return
        width = 30
        filled = int(width * self.tasks / max(self.total_tasks, 1))
        elapsed = time.perf_counter() - self.started
        sys.stderr.write(
            f"\r[{'#' * filled}{'.' * (width - filled)}] {self.tasks}/{self.total_tasks} tasks "
            f"{self.points}/{self.total_points} points {elapsed:6.0f} s"
        )
        sys.stderr.flush()

    def close(self) -> None:
        if self.enabled:
            sys.stderr.write("\n")


def check_writable(out: str) -> None:
    """Raises :class:`SpecError` unless ``out`` is or can be created as a writable folder (checked without
    creating anything)."""
    path = os.path.abspath(out)
    if os.path.exists(path):
        if not os.path.isdir(path):
            raise SpecError(f"output folder `{out}` cannot be written: it is a file")
        probe = path
    else:
        probe = os.path.dirname(path)
        while not os.path.exists(probe):
            probe = os.path.dirname(probe)
        if not os.path.isdir(probe):
            raise SpecError(f"output folder `{out}` cannot be written: `{probe}` is a file")
    if not os.access(probe, os.W_OK | os.X_OK):
        raise SpecError(f"output folder `{out}` cannot be written: no write permission on `{probe}`")


def check_same_study(out: str, study: Study) -> None:
    """A folder that already holds a study must hold this one (same spec and base parameters)."""
    manifest = os.path.join(out, "study.json")
    if os.path.exists(manifest):
        with open(manifest, encoding="utf-8") as f:
            digest = json.load(f).get("digest")
        if digest != study.digest:
            raise SpecError(
                f"output folder `{out}` holds another study (digest {digest}, this one {study.digest}): "
                "use a new folder, or delete it to start over"
            )


def connect(scheduler: str | None, workers: int | None, timeout: float):
    """A dask client: of the cluster at ``scheduler``, or of a new LocalCluster with ``workers`` single-threaded
    worker processes (default: one per core). Raises :class:`SpecError` if the scheduler cannot be reached."""
    from dask.distributed import Client, LocalCluster

    if scheduler:
        try:
            return Client(scheduler, timeout=timeout)
        except Exception as e:  # noqa: BLE001 - OSError, TimeoutError, ValueError for a bad address
            raise SpecError(f"scheduler `{scheduler}` cannot be reached within {timeout:g} s: {e}") from None
    n = workers or os.cpu_count() or 1
    cluster = LocalCluster(
        n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0", silence_logs=logging.ERROR
    )
    return Client(cluster)


def close(client) -> None:
    """Closes ``client`` and the LocalCluster it started, if any."""
    cluster = getattr(client, "cluster", None)
    client.close()
    if cluster is not None:
        cluster.close()


def _atomic_parquet(frame: pd.DataFrame, path: str) -> None:
    tmp = path + ".tmp"
    frame.to_parquet(tmp, index=False)
    os.replace(tmp, path)


def _task_files(out: str, task: SegmentTask, failed: bool = False) -> tuple[str, str]:
    stem = os.path.join(out, "tasks", task.task_id + (".failed" if failed else ""))
    return stem + ".points.parquet", stem + ".samples.parquet"


def all_tasks(study: Study) -> list[SegmentTask]:
    tasks: list[SegmentTask] = []
    for s in study.sweeps:
        tasks.extend(segment_tasks(s.index, s.values, s.params, study.omegas, study.window))
    return tasks


def run_study(
    study: Study,
    out: str,
    client,
    progress: bool = True,
    on_task: Callable[[SegmentTask], None] | None = None,
) -> dict[str, Any]:
    """Runs every task of ``study`` not yet finished in ``out`` on ``client``, then writes the tables, the maps
    and DIR/summary.json; returns the summary. ``out`` must have been checked (:func:`check_writable`)."""
    os.makedirs(os.path.join(out, "tasks"), exist_ok=True)
    with open(os.path.join(out, "study.json"), "w", encoding="utf-8") as f:
        json.dump({"name": study.name, "digest": study.digest, "points": study.points, "spec": study.spec}, f,
                  indent=2, default=str)
    tasks = all_tasks(study)
    pending = [t for t in tasks if not all(os.path.exists(p) for p in _task_files(out, t))]
    skipped = len(tasks) - len(pending)
    pending_ids = {t.task_id for t in pending}
    done_points = sum(len(t.kept) for t in tasks if t.task_id not in pending_ids)
    bar = Progress(len(tasks), study.points, skipped, done_points, progress)
    started = time.perf_counter()
    from dask.distributed import as_completed

    futures = {client.submit(run_segment, t, key=f"{t.task_id}-{study.digest}", pure=False): t for t in pending}
    infrastructure_failures = 0
    for future in as_completed(futures):
        task = futures[future]
        if future.status == "finished":
            points, samples = future.result()
            failed_files = _task_files(out, task, failed=True)
            for p in failed_files:
                if os.path.exists(p):
                    os.remove(p)
            files = _task_files(out, task)
        else:  # the task never returned (its worker died, …): recorded, retried on a rerun
            infrastructure_failures += 1
            points, samples = failed_rows(task, f"task failed: {future.exception()!r}")
            files = _task_files(out, task, failed=True)
        _atomic_parquet(samples, files[1])
        _atomic_parquet(points, files[0])  # the points file last: its presence marks the task finished
        if on_task:
            on_task(task)
        bar.advance(len(task.kept))
    bar.close()
    wall = time.perf_counter() - started
    summary = collect(study, out)
    summary.update(
        wall_seconds_this_run=wall,
        tasks_run=len(pending),
        tasks_skipped=skipped,
        tasks_lost=infrastructure_failures,
        workers=len(client.scheduler_info().get("workers", {})),
    )
    if len(pending):
        summary["points_per_second_this_run"] = sum(len(t.kept) for t in pending) / wall
    summary["worker_peak_rss_mib"] = sorted(client.run(_peak_rss_mib).values())
    with open(os.path.join(out, "summary.json"), "w", encoding="utf-8") as f:
        json.dump(summary, f, indent=2)
    return summary


def _peak_rss_mib() -> float:
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def collect(study: Study, out: str) -> dict[str, Any]:
    """Merges the task files into DIR/points.parquet and DIR/samples.parquet and draws the maps."""
    point_frames, sample_frames = [], []
    for task in all_tasks(study):
        for failed in (False, True):
            pf, sf = _task_files(out, task, failed)
            if os.path.exists(pf):
                point_frames.append(pd.read_parquet(pf))
                sample_frames.append(pd.read_parquet(sf))
                break
    points = pd.concat(point_frames, ignore_index=True)
    for name in study.design:  # a parameter with text and number values (friction: a law or a constant mu)
        if name in points and points[name].dtype == object:
            points[name] = points[name].astype(str)
    points = points.sort_values(["sweep", "omega"], kind="stable").reset_index(drop=True)
    samples = pd.concat(sample_frames, ignore_index=True)
    _atomic_parquet(points, os.path.join(out, "points.parquet"))
    _atomic_parquet(samples, os.path.join(out, "samples.parquet"))
    # maps of a grid (a sampling design has no plane of fixed other values to draw)
    drawn = maps.draw_all(points, study.design, out, study.name) if "grid" in study.spec else []
    failed = points["family"].isin(["failed", "diverged"])
    return {
        "name": study.name,
        "points": int(len(points)),
        "failed_or_diverged": int(failed.sum()),
        "cpu_seconds_of_tasks": float(points.drop_duplicates("task")["task_cpu_seconds"].sum()),
        "regimes": {k: int(v) for k, v in points["family"].value_counts().items()},
        "maps": drawn,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m geartrain.study", description=__doc__.split("\n\n")[0])
    parser.add_argument("spec", help="study specification (TOML)")
    parser.add_argument("--out", required=True, help="output folder (a rerun resumes it)")
    parser.add_argument("--scheduler", help="address of an existing dask scheduler, e.g. tcp://host:8786")
    parser.add_argument("--workers", type=int, help="LocalCluster workers (default: one per core)")
    parser.add_argument("--connect-timeout", type=float, default=10.0, help="seconds to reach --scheduler")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)
    try:
        if args.workers is not None and args.workers < 1:
            raise SpecError(f"--workers = {args.workers} is outside the allowed range >= 1")
        study = load(args.spec)
        check_writable(args.out)
        if os.path.isdir(args.out):
            check_same_study(args.out, study)
        client = connect(args.scheduler, args.workers, args.connect_timeout)
    except SpecError as e:
        print(f"geartrain.study: error: {e}", file=sys.stderr)
        return 2
    try:
        print(
            f"geartrain.study: {study.name}: {len(study.sweeps)} sweeps x {len(study.omegas)} Omega_I = "
            f"{study.points} points in {len(study.sweeps) * study.window.segments} tasks on "
            f"{len(client.scheduler_info().get('workers', {}))} workers",
            file=sys.stderr,
        )
        summary = run_study(study, args.out, client, progress=not args.no_progress)
    finally:
        close(client)
    print(
        f"geartrain.study: {summary['points']} points ({summary['failed_or_diverged']} failed or diverged) in "
        f"{summary['wall_seconds_this_run']:.1f} s; {args.out}/points.parquet",
        file=sys.stderr,
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Scale of the Dask studies (python -m geartrain.study): points per second, the speed-up from 1 to 2 LocalCluster
workers, peak memory per worker, and the wall time extrapolated to a 64-core cluster.

    .venv/bin/python benches/study_scale.py [--spec examples/studies/crack_load_map.toml] [--speedup-sweeps 8]
                                            [--out out/study_scale]

1. the first --speedup-sweeps sweeps of the spec on 1 worker, then on 2 workers (fresh folders, same tasks);
2. the whole spec (>= 10^4 points for the default spec) on 2 workers.
Wall times on a shared machine are noisy: the CPU time of the tasks is printed beside them. The 64-core figure is
max(total task CPU time / 64, the longest task's CPU time) — the study's work spread perfectly, bounded by its
critical path; CPU times, because a task's wall time on a shared machine measures the other load too.
"""

import argparse
import dataclasses
import json
import os
import shutil
import time

import pandas as pd

from geartrain.spec import load
from geartrain.study import close, connect, run_study


def run(study, out, workers):
    shutil.rmtree(out, ignore_errors=True)
    client = connect(None, workers, 10.0)
    try:
        t0 = time.perf_counter()
        summary = run_study(study, out, client, progress=False)
        wall = time.perf_counter() - t0
    finally:
        close(client)
    points = pd.read_parquet(os.path.join(out, "points.parquet"))
    tasks = points.drop_duplicates("task")
    return {
        "workers": workers,
        "points": len(points),
        "wall_s": wall,
        "points_per_s": len(points) / wall,
        "task_cpu_s": float(tasks["task_cpu_seconds"].sum()),
        "cpu_ms_per_point": 1e3 * float(tasks["task_cpu_seconds"].sum()) / len(points),
        "longest_task_s": float(tasks["task_seconds"].max()),
        "longest_task_cpu_s": float(tasks["task_cpu_seconds"].max()),
        "worker_peak_rss_mib": summary["worker_peak_rss_mib"],
        "failed_or_diverged": summary["failed_or_diverged"],
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--spec", default="examples/studies/crack_load_map.toml")
    parser.add_argument("--speedup-sweeps", type=int, default=8)
    parser.add_argument("--out", default="out/study_scale")
    args = parser.parse_args()
    study = load(args.spec)
    small = dataclasses.replace(study, sweeps=study.sweeps[: args.speedup_sweeps], digest=study.digest + "-small")
    one = run(small, os.path.join(args.out, "speedup_1"), 1)
    two = run(small, os.path.join(args.out, "speedup_2"), 2)
    full = run(study, os.path.join(args.out, "full"), 2)
    t64 = max(full["task_cpu_s"] / 64, full["longest_task_cpu_s"])
    report = {
        "spec": args.spec,
        "periods": f"{study.window.transient_periods} + {study.window.periods} mesh periods per point",
        "speedup_1_to_2_workers_wall": one["wall_s"] / two["wall_s"],
        "one_worker": one,
        "two_workers": two,
        "full": full,
        "extrapolated_64_core_wall_s": t64,
    }
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "scale.json"), "w") as f:
        json.dump(report, f, indent=2)
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()

"""Figures of the drive train (a script, not a timed test): the real-time factor of the coupled system at the 1e-4 s
communication step in libcosim and in the FMPy master (simulated time / process CPU time, median of 3 runs, side by
side), and the efficiency and speed ratio seen in the system in steady operation.

    .venv/bin/python examples/drivetrain/figures.py [--stop 4.5]
"""

import argparse
import statistics

import numpy as np

import run


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--stop", type=float, default=4.5, help="simulated time per run [s]")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args(argv)
    run_up = 2.0
    for master, simulate in [("libcosim", run.run_libcosim), ("fmpy", run.run_fmpy)]:
        cpu = [simulate(run_up, args.stop, 0.0, record=False) for _ in range(args.repeats)]
        median = statistics.median(cpu)
        print(f"{master:8s}: {args.stop} s simulated in {median:.3f} s CPU (median of {args.repeats}: "
              f"{', '.join(f'{c:.3f}' for c in cpu)}), real-time factor {args.stop / median:.2f}")
    kinematic = (100 / 29) * (90 / 36) * (1 + 100 / 28)
    for case, crack in [("healthy", 0.0), ("cracked", run.CRACK)]:
        r = run.run_libcosim(run_up, args.stop, crack)
        efficiency, ratio = run.system_figures(r, run_up)
        print(f"{case}: efficiency P_out/P_in = {efficiency:.6f}, speed ratio = {ratio:.6f} "
              f"(kinematic {kinematic:.6f}, relative {ratio / kinematic - 1:+.2e})")


if __name__ == "__main__":
    np.seterr(all="raise")
    main()

"""What the sensitivity and calibration commands share: the Ω_I window options, a study of given sweeps run on a
cluster into a folder (resumable like any study), and the error handling of :mod:`geartrain.study`."""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from typing import Any, Callable

import geartrain

from . import study_params
from .spec import SpecError, Study, Sweep
from .study import check_writable, close, connect, run_study
from .tasks import Window


def add_window_options(parser: argparse.ArgumentParser, step: float, transient: int, periods: int) -> None:
    parser.add_argument("--out", required=True, help="output folder (a rerun resumes it)")
    parser.add_argument("--omega-start", type=float, default=0.4)
    parser.add_argument("--omega-stop", type=float, default=2.5)
    parser.add_argument("--omega-step", type=float, default=step)
    parser.add_argument("--transient-periods", type=int, default=transient)
    parser.add_argument("--periods", type=int, default=periods, help="kept periods (400: the excitation repeat)")
    parser.add_argument("--scheduler", help="address of an existing dask scheduler")
    parser.add_argument("--workers", type=int, help="LocalCluster workers (default: one per core)")
    parser.add_argument("--no-progress", action="store_true")


def window_of(args: argparse.Namespace) -> tuple[list[float], Window]:
    try:
        omegas = geartrain.omega_range(args.omega_start, args.omega_stop, args.omega_step, "--omega")
    except ValueError as e:
        raise SpecError(str(e)) from None
    if not omegas or omegas[0] <= 0:
        raise SpecError(f"--omega-start = {args.omega_start} is outside the allowed range (0, inf)")
    if args.periods < 8:
        raise SpecError(f"--periods = {args.periods} is outside the allowed range >= 8")
    if args.transient_periods < 0:
        raise SpecError(f"--transient-periods = {args.transient_periods} is outside the allowed range >= 0")
    return omegas, Window(args.transient_periods, args.periods, geartrain._native.DIVERGENCE_BOUND, "continuation_up", 1, 3)


def make_study(name: str, base: dict[str, Any], designs: list[dict[str, Any]], omegas: list[float],
               window: Window) -> Study:
    """A study of one sweep per design (study-parameter values applied to ``base``)."""
    sweeps = []
    for i, values in enumerate(designs):
        try:
            sweeps.append(Sweep(i, values, study_params.with_values(base, values)))
        except study_params.StudyParameterError as e:
            raise SpecError(str(e)) from None
    canonical = json.dumps({"designs": designs, "base": base, "omegas": omegas, "window": window.__dict__},
                           sort_keys=True, default=str)
    spec = {"name": name, "designs": designs, "omega": omegas, "window": window.__dict__}
    return Study(name, omegas, window, sorted({k for d in designs for k in d}), sweeps,
                 hashlib.sha256(canonical.encode()).hexdigest()[:16], spec)


def run_command(args: argparse.Namespace, body: Callable[[Any], None]) -> int:
    """Checks the output folder, connects (exit 2 on bad input), runs ``body(client)``, closes."""
    try:
        if args.workers is not None and args.workers < 1:
            raise SpecError(f"--workers = {args.workers} is outside the allowed range >= 1")
        check_writable(args.out)
        client = connect(args.scheduler, args.workers, 10.0)
    except SpecError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    try:
        body(client)
    finally:
        close(client)
    return 0


__all__ = ["add_window_options", "close", "make_study", "run_command", "run_study", "window_of"]

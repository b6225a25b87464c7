"""Study specifications (TOML): the base parameter set, the Ω_I values, the per-point window and the design — a
grid (the Cartesian product of lists of values) or a sampling design over bounds — expanded into sweeps, each with
its validated parameter set. Every problem is a :class:`SpecError` raised before any work starts.

Example (see examples/studies/)::

    name = "crack length x Omega_I, case C"
    case = "C"                  # optional: A, B, C applied to the base
    params_file = "base.toml"   # optional, relative to this file; or an inline [params] table
    transient_periods = 100
    transient = "auto"          # optional: "full" discards transient_periods at every point (--full-transient)
    periods = 400
    segments = 1                # contiguous Omega_I segments per sweep (tasks); results depend on it, not on workers
    sweep = "continuation_up"   # or "continuation_down", "fixed_state" (every point from its static solution)

    [omega]
    start = 0.4
    stop = 2.5
    step = 0.02                 # or: values = [0.5, 0.6]

    [grid]
    "crack.length_mm" = [0.0, 0.5, 1.0, 1.5]
    "operating.input_torque" = { start = 3.0, stop = 9.0, step = 1.5 }

    # or, instead of [grid]:
    # [sampling]
    # method = "latin_hypercube"
    # samples = 20
    # seed = 1
    # [sampling.bounds]
    # "operating.damping_ratio" = [0.04, 0.10]
"""

from __future__ import annotations

import dataclasses
import hashlib
import itertools
import json
import os
import tomllib
from typing import Any

import geartrain

from . import study_params
from .tasks import SWEEP_SETTINGS, Window

_TOP_KEYS = {
    "name", "case", "params_file", "params", "transient_periods", "transient", "periods", "divergence_bound", "sweep",
    "segments", "overlap", "omega", "grid", "sampling",
}


class SpecError(ValueError):
    """A study specification that cannot run."""


@dataclasses.dataclass
class Sweep:
    index: int
    values: dict[str, Any]
    params: dict[str, Any]


@dataclasses.dataclass
class Study:
    name: str
    omegas: list[float]
    window: Window
    design: list[str]
    sweeps: list[Sweep]
    digest: str
    spec: dict[str, Any]

    @property
    def points(self) -> int:
        return len(self.omegas) * len(self.sweeps)


def _int(spec: dict[str, Any], key: str, default: int, lo: int) -> int:
    v = spec.get(key, default)
    if isinstance(v, bool) or not isinstance(v, int) or v < lo:
        raise SpecError(f"`{key}` = {v!r} is outside the allowed range: an integer >= {lo}")
    return v


def _range(name: str, table: Any) -> list[Any]:
    """A list of values, or an inclusive {start, stop, step} range (the CLI's START:STOP:STEP)."""
    if isinstance(table, list):
        if not table:
            raise SpecError(f"`{name}` is an empty list: give at least one value")
        return table
    if isinstance(table, dict):
        if "values" in table:
            extra = set(table) - {"values"}
            if extra:
                raise SpecError(f"`{name}`: unknown keys {sorted(extra)} beside `values`")
            return _range(name, table["values"])
        missing = {"start", "stop", "step"} - set(table)
        extra = set(table) - {"start", "stop", "step"}
        if missing or extra:
            raise SpecError(
                f"`{name}` must be a list of values or a table with start, stop and step"
                + (f" (missing {sorted(missing)})" if missing else "")
                + (f" (unknown {sorted(extra)})" if extra else "")
            )
        try:
            return geartrain.omega_range(table["start"], table["stop"], table["step"], name)
        except (ValueError, TypeError) as e:
            raise SpecError(f"`{name}`: {e}") from None
    raise SpecError(f"`{name}` = {table!r} must be a list of values or a table with start, stop and step")


def _base_params(spec: dict[str, Any], spec_dir: str) -> dict[str, Any]:
    if "params_file" in spec and "params" in spec:
        raise SpecError("give either `params_file` or a [params] table, not both")
    try:
        if "params_file" in spec:
            path = os.path.join(spec_dir, spec["params_file"])
            base = geartrain.load_params(path)
        else:
            base = geartrain.validate(spec.get("params", {}))
        if "case" in spec:
            base = geartrain.case_params(str(spec["case"]), base)
    except (ValueError, OSError) as e:
        raise SpecError(f"base parameter set: {e}") from None
    return base


def _design(spec: dict[str, Any]) -> tuple[list[str], list[dict[str, Any]]]:
    if "grid" in spec and "sampling" in spec:
        raise SpecError("give either a [grid] or a [sampling] design, not both")
    if "sampling" in spec:
        return _sampling(spec["sampling"])
    grid = spec.get("grid", {})
    if not isinstance(grid, dict):
        raise SpecError("[grid] must be a table of study parameter = list of values")
    names = list(grid)
    lists = [_range(f"grid.{n}", grid[n]) for n in names]
    return names, [dict(zip(names, combo)) for combo in itertools.product(*lists)]


def _sampling(s: Any) -> tuple[list[str], list[dict[str, Any]]]:
    if not isinstance(s, dict):
        raise SpecError("[sampling] must be a table")
    extra = set(s) - {"method", "samples", "seed", "bounds"}
    if extra:
        raise SpecError(f"[sampling]: unknown keys {sorted(extra)} (allowed: method, samples, seed, bounds)")
    method = s.get("method", "latin_hypercube")
    if method not in ("latin_hypercube", "sobol"):
        raise SpecError(f"sampling.method = {method!r} is not one of \"latin_hypercube\", \"sobol\"")
    n = _int(s, "samples", 10, 1)
    seed = _int(s, "seed", 0, 0)
    bounds = s.get("bounds")
    if not isinstance(bounds, dict) or not bounds:
        raise SpecError("[sampling.bounds] must name at least one study parameter = [low, high]")
    names = list(bounds)
    for name in names:
        b = bounds[name]
        if not (isinstance(b, list) and len(b) == 2 and all(isinstance(x, (int, float)) for x in b) and b[0] < b[1]):
            raise SpecError(f"sampling.bounds.{name} = {b!r} must be [low, high] with low < high")
    problem = {"num_vars": len(names), "names": names, "bounds": [list(map(float, bounds[k])) for k in names]}
    if method == "latin_hypercube":
        from SALib.sample import latin

        x = latin.sample(problem, n, seed=seed)
    else:
        from SALib.sample import sobol

        x = sobol.sample(problem, n, calc_second_order=False, seed=seed)
    return names, [dict(zip(names, map(float, row))) for row in x]


def load(path: str) -> Study:
    """Reads, expands and validates the study at ``path``; raises :class:`SpecError`."""
    try:
        with open(path, "rb") as f:
            spec = tomllib.load(f)
    except OSError as e:
        raise SpecError(f"study file `{path}`: {e.strerror or e}") from None
    except tomllib.TOMLDecodeError as e:
        raise SpecError(f"study file `{path}` could not be parsed: {e}") from None
    extra = set(spec) - _TOP_KEYS
    if extra:
        raise SpecError(f"study file `{path}`: unknown keys {sorted(extra)} (allowed: {', '.join(sorted(_TOP_KEYS))})")
    base = _base_params(spec, os.path.dirname(os.path.abspath(path)))
    if "omega" not in spec:
        raise SpecError("[omega] is missing: give start, stop, step or values")
    omegas = [float(w) for w in _range("omega", spec["omega"])]
    if any(not (w > 0) for w in omegas) or any(b <= a for a, b in zip(omegas, omegas[1:])):
        raise SpecError(f"omega values must be > 0 and strictly ascending, got {omegas[:5]}…")
    sweep = spec.get("sweep", SWEEP_SETTINGS[0])
    if sweep not in SWEEP_SETTINGS:
        raise SpecError(f"`sweep` = {sweep!r} is not one of {', '.join(map(repr, SWEEP_SETTINGS))}")
    transient = spec.get("transient", "auto")
    if transient not in ("auto", "full"):
        raise SpecError(f"`transient` = {transient!r} is not one of \"auto\", \"full\"")
    bound = spec.get("divergence_bound", geartrain._native.DIVERGENCE_BOUND)
    if not (isinstance(bound, (int, float)) and 0 < bound < float("inf")):
        raise SpecError(f"`divergence_bound` = {bound!r} is outside the allowed range (0, inf)")
    window = Window(
        transient_periods=_int(spec, "transient_periods", 400, 0),
        periods=_int(spec, "periods", 400, 8),
        divergence_bound=float(bound),
        sweep=sweep,
        segments=_int(spec, "segments", 1, 1),
        overlap=_int(spec, "overlap", 3, 0),
        transient=transient,
    )
    if window.segments > len(omegas):
        raise SpecError(f"`segments` = {window.segments} is outside the allowed range 1 ..= {len(omegas)} (the Omega_I count)")
    names, combos = _design(spec)
    sweeps = []
    for i, values in enumerate(combos):
        try:
            sweeps.append(Sweep(i, values, study_params.with_values(base, values)))
        except study_params.StudyParameterError as e:
            raise SpecError(str(e)) from None
    canonical = json.dumps({"spec": spec, "base": base}, sort_keys=True, default=str)
    return Study(
        name=str(spec.get("name", os.path.splitext(os.path.basename(path))[0])),
        omegas=omegas,
        window=window,
        design=names,
        sweeps=sweeps,
        digest=hashlib.sha256(canonical.encode()).hexdigest()[:16],
        spec=spec,
    )

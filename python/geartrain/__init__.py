"""GearTrain in Python: the multistage gear-train model (two spur stages, a 4-planet stage, a cracked pinion tooth,
flash temperature; Zhang, Li, Li 2024) over its Rust library.

Parameter sets are plain dicts nested like the TOML parameter file; a dict may hold only the fields that differ
from the defaults (the paper's case). Every function validates its parameter set in Rust and raises
``ValueError`` with the model's message (the parameter, its value and the allowed range). The GIL is released
while Rust computes, so threads and Dask workers run in parallel.

>>> import geartrain
>>> p = geartrain.case_params("B")
>>> point = geartrain.run_point(p, 1.08, transient_periods=100, periods=400)
>>> point["regime"], point["poincare"].shape

Distributed studies: ``python -m geartrain.study SPEC.toml --out DIR`` (see :mod:`geartrain.study`).
"""

from __future__ import annotations

import os
from typing import Any, Mapping, Sequence

import numpy as np

from . import _native

__all__ = [
    "STATE_SIZE",
    "case_params",
    "compare_with_paper",
    "condition_indicators",
    "deepest_crack_mm",
    "default_params",
    "detection",
    "diagnose",
    "load_params",
    "mesh_tables",
    "modal",
    "omega_range",
    "paper_observations",
    "params_from_toml",
    "reference_intervals",
    "run_point",
    "segment_ranges",
    "sweep",
    "synchronous_average",
    "validate",
]

#: Length of the model state: 10 displacements, 10 velocities, the stage-I mesh phase.
STATE_SIZE = 21

Params = Mapping[str, Any]


def default_params() -> dict[str, Any]:
    """The complete default parameter set (the paper's case, MODEL.md §2) as a dict."""
    return _native.default_params()


def params_from_toml(text: str) -> dict[str, Any]:
    """A parameter set from TOML text (the format of ``gearsim --params``), merged over the defaults, validated."""
    return _native.params_from_toml(text)


def load_params(path: str | os.PathLike[str]) -> dict[str, Any]:
    """A parameter set from a ``.toml`` or ``.json`` file, merged over the defaults, validated."""
    path = os.fspath(path)
    with open(path, encoding="utf-8") as f:
        text = f.read()
    if path.lower().endswith(".json"):
        import json

        return validate(json.loads(text))
    if path.lower().endswith(".toml"):
        return params_from_toml(text)
    raise ValueError(f"parameter file `{path}` has an unknown extension; use .toml or .json")


def validate(params: Params | None = None) -> dict[str, Any]:
    """``params`` merged over the defaults and validated: the complete set, or ``ValueError`` naming the problem."""
    return _native.normalize_params(params)


def case_params(case: str, params: Params | None = None) -> dict[str, Any]:
    """``params`` (default: the defaults) set up as paper case ``A`` (healthy, no flash temperature), ``B``
    (healthy, flash temperature) or ``C`` (flash temperature + crack q = 1.0 mm at 70°)."""
    return _native.case_params(case, params)


def mesh_tables(params: Params | None = None) -> dict[str, Any]:
    """The four mesh tables (keys ``I``, ``II``, ``sp``, ``rp``; each a dict of numpy arrays over the mesh phase in
    cycles: ``k_sum``, ``k_t``, ``mu``, ``lambda``, ``arm_driver``, ``arm_driven``, ``t_flash``, ``t_contact``,
    plus ``k_avg``, ``k_amp``, ``k_phase``, ``contact_ratio``) and ``omega_e`` [rad/s]."""
    return _native.mesh_tables(params)


def run_point(
    params: Params | None,
    omega: float,
    *,
    transient_periods: int = 400,
    periods: int = 400,
    samples_per_period: int = 32,
    lyapunov: str = "when_unlocked",
    divergence_bound: float = _native.DIVERGENCE_BOUND,
    start: np.ndarray | None = None,
    time_series: bool = False,
) -> dict[str, Any]:
    """One operating point at Ω_I = ``omega`` from the static solution (or from ``start``, a state of length
    :data:`STATE_SIZE`, e.g. a previous point's ``final_state``).

    Returns a dict: ``regime`` (e.g. ``"periodic-1"``, ``"quasi-periodic"``, ``"2T-quasi-periodic"``, ``"chaotic"``,
    ``"diverged"``), ``family``, ``lyapunov`` (largest exponent per T_I, or None when the excitation-locked test
    passed and ``lyapunov="when_unlocked"``), ``locked_ratio``, ``poincare`` (periods × 2 array of u_I, du_I/dτ at
    τ = nT_I), ``section_times``, ``lines`` (identified spectral lines of u_I: label, order, amplitude, floor,
    peak_to_floor, relative_amplitude, present, visible), ``spectrum`` (``order``, ``amplitude``), ``final_state``,
    ``diverged_at`` / ``diverged_reason``, ``stats``; with ``time_series=True`` also ``tau`` and ``states``.
    """
    return _native.run_point(
        params,
        float(omega),
        transient_periods=int(transient_periods),
        periods=int(periods),
        samples_per_period=int(samples_per_period),
        lyapunov=lyapunov,
        divergence_bound=float(divergence_bound),
        start=None if start is None else np.ascontiguousarray(start, dtype=np.float64),
        time_series=bool(time_series),
    )


def sweep(
    params: Params | None,
    omegas: Sequence[float] | np.ndarray,
    *,
    sweep: str = "continuation_up",
    segments: int | None = None,
    overlap: int = 3,
    transient_periods: int = 400,
    periods: int = 400,
    divergence_bound: float = _native.DIVERGENCE_BOUND,
    transient: str = "auto",
    rtol: float = _native.POINT_RTOL,
    atol: float = _native.POINT_ATOL,
) -> dict[str, Any]:
    """The bifurcation sweep over the ascending Ω_I values ``omegas`` under the sweep setting ``sweep``
    (``gearsim bifurcation --sweep``): ``"continuation_up"`` (warm-start continuation upwards),
    ``"continuation_down"`` (downwards) or ``"fixed_state"`` (every point from its own static solution, the
    same as independent runs); ``segments`` contiguous segments in parallel on Rust threads (default one per core;
    under continuation each later segment starts ``overlap`` points early and drops them), exactly the
    computation of ``gearsim bifurcation``.
    ``transient="auto"`` (the CLI's default): a point that continues from an excitation-locked one first tries a
    short transient and keeps it only if the kept window passes the locked test; ``"full"`` discards
    ``transient_periods`` at every point (``--full-transient``). ``rtol``, ``atol``: the integrator's tolerances
    (``--rtol``, ``--atol``; with the default cubic mesh tables 1e-4 and 1e-6 give smaller sample errors than the
    linear tables, ``{"options": {"table_interpolation": "linear"}}``, at 1e-6 and 1e-9; with the classical
    Runge–Kutta method at the stability-bound points (``method`` in the result) the case-B sweep takes 0.44 of the
    former right-hand sides, docs/MODEL.md §11).

    Returns a dict of per-point arrays in Ω order (``omega``, ``regime``, ``family``, ``lyapunov``,
    ``locked_ratio``, ``diverged_at``, ``diverged_reason``, ``rhs_calls``, ``method``: the integration method
    that ran, ``transient_periods``: the periods discarded; ``shape``: the look of the Poincaré map,
    ``"periodic-n"``, ``"quasi-periodic"``, ``"2T-quasi-periodic"``, ``"nT-quasi-periodic"`` or ``"scattered"``, None
    for a diverged point, with ``shape_spread``, ``shape_clusters`` and ``shape_thickness``, docs/MODEL.md §13) and
    the Poincaré samples u_I(nT) as ``sample_omega``, ``sample_u``. A diverged point is a result
    (regime ``diverged`` with its reason)."""
    return _native.sweep(
        params,
        [float(w) for w in omegas],
        sweep=sweep,
        segments=segments,
        overlap=int(overlap),
        transient_periods=int(transient_periods),
        periods=int(periods),
        divergence_bound=float(divergence_bound),
        transient=transient,
        rtol=float(rtol),
        atol=float(atol),
    )


def segment_ranges(omegas: Sequence[float], segments: int, sweep: str = "continuation_up") -> list[tuple[int, int]]:
    """The contiguous segments ``[start, end)`` (indices in sweep order) that :func:`sweep` and
    ``gearsim bifurcation --segments`` cut ``omegas`` into, balanced by the expected cost of each point."""
    return _native.segment_ranges([float(w) for w in omegas], int(segments), sweep)


def omega_range(start: float, stop: float, step: float, name: str = "omega") -> list[float]:
    """The inclusive range ``start, start + step, …, ≤ stop`` exactly as the CLI's ``START:STOP:STEP``."""
    return _native.parameter_range(name, float(start), float(stop), float(step))


def modal(params: Params | None = None) -> dict[str, Any]:
    """Linearised natural frequencies at the mean mesh stiffnesses: ``omega`` [rad/s], ``hz``,
    ``omega_over_omega_e``, mode shapes ``angles`` and ``deflections`` (modes × coordinates), ``omega_e``,
    ``k_mean``."""
    return _native.modal(params)


def reference_intervals(case: str) -> list[dict[str, Any]]:
    """The paper's regime intervals in Ω_I for case ``A``, ``B`` or ``C`` (MODEL.md §7)."""
    return _native.reference_intervals(case)


def paper_observations(case: str) -> list[dict[str, Any]]:
    """The paper's single-point observations of case ``B`` (Fig. 7) or ``C`` (Fig. 12), none for ``A``
    (MODEL.md §7): ``omega``, the paper's ``regime`` family, the spectral ``lines`` it shows, and ``only`` when
    the paper says no other line is visible."""
    return _native.paper_observations(case)


def compare_with_paper(omegas: Sequence[float], regimes: Sequence[str], case: str) -> dict[str, Any]:
    """Merges classified points into regime intervals and compares them with the paper's for ``case``: the
    aligned ``boundaries`` (from, to, reference, simulated, one_sided), ``mean_abs_error`` (both neighbours
    aligned), ``mean_abs_error_with_one_sided``, ``intervals`` and the unmatched counts."""
    return _native.compare_with_paper([float(w) for w in omegas], list(regimes), case)


def diagnose(
    params: Params | None = None,
    *,
    motor_hz: Sequence[float] | None = None,
    loads: Sequence[float] | None = None,
    crack_steps: int | None = None,
    healthy_runs: int | None = None,
    load_scatter: float | None = None,
    te_phase_scatter: float | None = None,
    noise: float | None = None,
    band_sigmas: float | None = None,
    revolutions: int | None = None,
    transient_periods: int | None = None,
    samples_per_mesh: int | None = None,
    seed: int | None = None,
) -> dict[str, Any]:
    """The crack-detection study of MODEL.md §15.4, as ``gearsim diagnose`` runs it (a setting left ``None`` takes
    the study's default: motor 40 Hz, load 1, 15 crack steps to q_max, 20 healthy runs with the torques varied by
    2 % rms and the transmission-error phase by 0.1 rad rms (``te_phase_scatter``), noise 10 % of each sensor's
    healthy standard deviation, band ± 3σ, 8 revolutions averaged).

    Returns ``deepest_crack_mm``, ``indicators`` (the names) and ``conditions``: per speed and load ``motor_hz``,
    ``load`` and ``sensors`` (``"F_I"``, ``"alpha_I1"``, ``"w_ripple_I1"``: the mesh force, the I1 angular
    acceleration and the I1 speed less its mean), each with ``crack_mm`` (the sweep), ``sweep`` and
    ``healthy`` (one array per indicator), ``healthy_load_factor``, ``healthy_te_phase_offset`` [rad], ``band``
    (``mean``, ``std``, ``lower``, ``upper`` per indicator), ``detection_mm`` and ``sustained_detection_mm`` (per indicator, ``None`` when not
    detected)."""
    return _native.diagnose(
        params,
        motor_hz=None if motor_hz is None else [float(f) for f in motor_hz],
        loads=None if loads is None else [float(x) for x in loads],
        crack_steps=crack_steps,
        healthy_runs=healthy_runs,
        load_scatter=load_scatter,
        te_phase_scatter=te_phase_scatter,
        noise=noise,
        band_sigmas=band_sigmas,
        revolutions=revolutions,
        transient_periods=transient_periods,
        samples_per_mesh=samples_per_mesh,
        seed=seed,
    )


def deepest_crack_mm(params: Params | None = None) -> float:
    """The deepest crack the stiffness model allows on one I1 tooth at ν = 70° (its tip on the tooth centre line,
    MODEL.md §4.3), the end of ``diagnose``'s sweep [mm]."""
    return _native.deepest_crack(params)


def synchronous_average(signal: Any, angle: Any, samples_per_revolution: int) -> dict[str, Any]:
    """Resamples ``signal`` (uniform in time) at ``samples_per_revolution`` equal steps of the shaft angle ``angle``
    [rad, strictly increasing, same instants] from its first whole revolution, and averages the whole revolutions
    (MODEL.md §15.1): ``average``, ``revolutions``, ``start_angle``."""
    return _native.synchronous_average(
        np.ascontiguousarray(signal, dtype=np.float64),
        np.ascontiguousarray(angle, dtype=np.float64),
        int(samples_per_revolution),
    )


def condition_indicators(average: Any, teeth: int, *, healthy: Sequence[Any] | None = None) -> dict[str, float]:
    """FM0, FM4, NA4, NB4, M6A, M8A, ER, SL, SLF and SER (MODEL.md §15.2) of one averaged revolution of the shaft
    of a gear with ``teeth`` teeth; NA4 and NB4 against the mean variances of the ``healthy`` averaged revolutions
    (without them: the record's own, i.e. kurtoses)."""
    return _native.condition_indicators(
        np.ascontiguousarray(average, dtype=np.float64),
        int(teeth),
        healthy=None if healthy is None else [[float(v) for v in r] for r in healthy],
    )


def detection(
    healthy: Sequence[float], crack_mm: Sequence[float], values: Sequence[float], *, band_sigmas: float = 3.0
) -> dict[str, Any]:
    """The healthy band of one indicator and the detection lengths of a crack sweep (MODEL.md §15.3), the rule of
    ``diagnose``: ``mean``, ``std`` (n − 1), ``lower``, ``upper`` (mean ∓ ``band_sigmas`` σ over the ``healthy``
    values), ``runs``; ``detection_mm``, the first of ``crack_mm`` (increasing) whose value in ``values`` leaves the
    band, and ``sustained_detection_mm``, the first from which every later value stays outside (``None``: not
    detected)."""
    return _native.detection(
        [float(v) for v in healthy],
        [float(q) for q in crack_mm],
        [float(v) for v in values],
        band_sigmas=float(band_sigmas),
    )

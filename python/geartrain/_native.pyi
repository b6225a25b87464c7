"""Type stubs of the Rust extension geartrain._native (python/src/). The documented API is geartrain/__init__.py."""

from typing import Any, Mapping, Sequence

import numpy as np
import numpy.typing as npt

DIVERGENCE_BOUND: float
POINT_RTOL: float
POINT_ATOL: float

def default_params() -> dict[str, Any]: ...
def params_from_toml(text: str) -> dict[str, Any]: ...
def normalize_params(params: Mapping[str, Any] | None = None) -> dict[str, Any]: ...
def case_params(case: str, params: Mapping[str, Any] | None = None) -> dict[str, Any]: ...
def mesh_tables(params: Mapping[str, Any] | None = None) -> dict[str, Any]: ...
def run_point(
    params: Mapping[str, Any] | None,
    omega: float,
    *,
    transient_periods: int = 400,
    periods: int = 400,
    samples_per_period: int = 32,
    lyapunov: str = "when_unlocked",
    divergence_bound: float = ...,
    start: npt.NDArray[np.float64] | None = None,
    time_series: bool = False,
) -> dict[str, Any]: ...
def sweep(
    params: Mapping[str, Any] | None,
    omegas: Sequence[float],
    *,
    sweep: str = "continuation_up",
    segments: int | None = None,
    overlap: int = 3,
    transient_periods: int = 400,
    periods: int = 400,
    divergence_bound: float = ...,
    transient: str = "auto",
    rtol: float = ...,
    atol: float = ...,
) -> dict[str, Any]: ...
def segment_ranges(omegas: Sequence[float], segments: int, sweep: str = "continuation_up") -> list[tuple[int, int]]: ...
def parameter_range(name: str, start: float, stop: float, step: float) -> list[float]: ...
def modal(params: Mapping[str, Any] | None = None) -> dict[str, Any]: ...
def compare_with_paper(omegas: Sequence[float], regimes: Sequence[str], case: str) -> dict[str, Any]: ...
def reference_intervals(case: str) -> list[dict[str, Any]]: ...
def paper_observations(case: str) -> list[dict[str, Any]]: ...
def diagnose(
    params: Mapping[str, Any] | None = None,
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
) -> dict[str, Any]: ...
def deepest_crack(params: Mapping[str, Any] | None = None) -> float: ...
def synchronous_average(
    signal: npt.NDArray[np.float64], angle: npt.NDArray[np.float64], samples_per_revolution: int
) -> dict[str, Any]: ...
def condition_indicators(
    average: npt.NDArray[np.float64], teeth: int, *, healthy: Sequence[Sequence[float]] | None = None
) -> dict[str, float]: ...
def detection(
    healthy: Sequence[float], crack_mm: Sequence[float], values: Sequence[float], *, band_sigmas: float = 3.0
) -> dict[str, Any]: ...

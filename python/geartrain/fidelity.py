"""The fidelity questions of the model as study inputs and outputs: the uncertain inputs of the paper's case
(MODEL.md §12, §13) with their ranges or alternatives, and what a sweep says about the paper's regime boundaries
and the jump (MODEL.md §7), the quantities the sensitivity screening and the calibration measure."""

from __future__ import annotations

import dataclasses
import math
from typing import Any, Sequence

import geartrain


@dataclasses.dataclass(frozen=True)
class UncertainInput:
    """A study parameter (:mod:`geartrain.study_params`) and its range [low, high] or its alternatives (levels:
    the first is the default reading)."""

    name: str
    parameter: str
    low: float | None = None
    high: float | None = None
    levels: tuple[Any, ...] | None = None
    default: Any = None
    #: cases in which the input means something (the thermal mode does not exist in case A: no flash)
    cases: tuple[str, ...] = ("A", "B", "C")

    def value(self, x: float) -> Any:
        """The input at x ∈ [0, 1]: linear in [low, high], or the level of the sub-interval x falls in."""
        if self.levels is None:
            return self.low + x * (self.high - self.low)
        i = min(int(x * len(self.levels)), len(self.levels) - 1)
        return self.levels[i]

    def unit(self, value: Any) -> float:
        """The inverse of :meth:`value`: x ∈ [0, 1] of ``value`` (the middle of a level's sub-interval)."""
        if self.levels is None:
            return (float(value) - self.low) / (self.high - self.low)
        return (self.levels.index(value) + 0.5) / len(self.levels)


#: The uncertain inputs of issue 12 / MODEL.md §12–§13, each with the default reading first.
INPUTS: tuple[UncertainInput, ...] = (
    UncertainInput("TE amplitude", "te_scale", 0.5, 1.5, default=1.0),
    UncertainInput("damping ratio", "operating.damping_ratio", 0.04, 0.10, default=0.07),
    UncertainInput("backlash", "backlash_scale", 0.5, 2.0, default=1.0),
    UncertainInput("damping mass", "options.damping_mass", levels=("equivalent", "gear"), default="equivalent"),
    UncertainInput("foundation", "options.foundation", levels=("paper", "sainsot"), default="paper"),
    UncertainInput("friction law", "friction", levels=("benedict_kelley", 0.06), default="benedict_kelley"),
    UncertainInput("thermal mode", "options.thermal_mode", levels=("m1", "m2"), default="m1", cases=("B", "C")),
    UncertainInput("inertia reading", "inertia_reading", levels=("table1", "disc"), default="table1"),
)


def values_for(case: str, x: Sequence[float], inputs: Sequence[UncertainInput] = INPUTS) -> dict[str, Any]:
    """Study-parameter values of the unit point ``x`` for ``case`` (inputs that do not apply are left out)."""
    return {i.parameter: i.value(xi) for i, xi in zip(inputs, x) if case in i.cases}


def default_values(case: str, inputs: Sequence[UncertainInput] = INPUTS) -> dict[str, Any]:
    return {i.parameter: i.default for i in inputs if case in i.cases}


def boundary_names(case: str) -> list[str]:
    """The paper's boundaries of ``case`` (regimes merged by family), e.g. ``periodic→chaotic @0.56``."""
    refs = geartrain.reference_intervals(case)
    merged: list[dict[str, Any]] = []
    for iv in refs:
        if merged and merged[-1]["regime"] == iv["regime"]:
            merged[-1]["end"] = iv["end"]
        else:
            merged.append(dict(iv))
    return [f"{a['regime']}→{b['regime']} @{a['end']:.2f}" for a, b in zip(merged, merged[1:])]


@dataclasses.dataclass
class Verdict:
    """A sweep against the paper: every boundary (None: no counterpart), the errors, the jump."""

    boundaries: list[float | None]
    references: list[float]
    one_sided: list[bool]
    mean_abs_error: float | None
    mean_abs_error_with_one_sided: float | None
    jump: float | None
    intervals: list[dict[str, Any]]
    unmatched_reference: int
    unmatched_simulated: int


def judge(omegas: Sequence[float], regimes: Sequence[str], case: str) -> Verdict:
    """Compares a sweep's regimes with the paper's intervals of ``case``; the jump is the end of the first
    interval when it is periodic and another regime follows (as `gearsim reproduce` reports it)."""
    c = geartrain.compare_with_paper(omegas, regimes, case)
    ivs = c["intervals"]
    jump = ivs[0]["end"] if len(ivs) >= 2 and ivs[0]["regime"] == "periodic" else None
    return Verdict(
        boundaries=[b["simulated"] for b in c["boundaries"]],
        references=[b["reference"] for b in c["boundaries"]],
        one_sided=[b["one_sided"] for b in c["boundaries"]],
        mean_abs_error=c["mean_abs_error"],
        mean_abs_error_with_one_sided=c["mean_abs_error_with_one_sided"],
        jump=jump,
        intervals=ivs,
        unmatched_reference=c["unmatched_reference"],
        unmatched_simulated=c["unmatched_simulated"],
    )


def fmt(x: float | None, digits: int = 3) -> str:
    return "n/a" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{digits}f}"

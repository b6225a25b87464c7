"""Regime maps of a study: for each varied study parameter, the parameter × Ω_I plane coloured by the regime family
of every point (the other varied parameters at their first value), e.g. the crack length × Ω_I stability map and
the load × Ω_I map."""

from __future__ import annotations

import os
from typing import Any

import pandas as pd

#: Colours of the regime families (as in gearsim's bifurcation PNGs: regular cool, irregular warm).
COLOURS = {
    "periodic": "#1f77b4",
    "quasi-periodic": "#2ca02c",
    "2T-quasi-periodic": "#9467bd",
    "chaotic": "#d62728",
    "diverged": "#000000",
    "failed": "#7f7f7f",
}


def _slice(points: pd.DataFrame, design: list[str], name: str) -> pd.DataFrame:
    """The points where every varied parameter but ``name`` has its first value."""
    keep = pd.Series(True, index=points.index)
    for other in design:
        if other != name and other in points:
            keep &= points[other] == points[other].iloc[0]
    return points[keep]


def draw_map(points: pd.DataFrame, name: str, path: str, title: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    values = points[name]
    numeric = pd.api.types.is_numeric_dtype(values)
    levels = sorted(values.unique(), key=lambda v: (str(type(v)), v))
    y = values if numeric else values.map({v: i for i, v in enumerate(levels)})
    omegas = sorted(points["omega"].unique())
    d_omega = (omegas[-1] - omegas[0]) / max(len(omegas) - 1, 1) if len(omegas) > 1 else 0.05
    fig, ax = plt.subplots(figsize=(9, 4.8), dpi=120)
    if numeric and len(levels) > 1:
        gaps = pd.Series(levels).diff().dropna()
        height = float(gaps.min())
    else:
        height = 0.8
    for family, group in points.groupby("family"):
        ax.bar(
            group["omega"], height, width=d_omega, bottom=y[group.index] - height / 2, color=COLOURS.get(family, "#bcbd22"),
            label=family, linewidth=0, align="center",
        )
    if not numeric:
        ax.set_yticks(range(len(levels)), [str(v) for v in levels])
    ax.set_xlabel("Omega_I")
    ax.set_ylabel(name)
    ax.set_title(title, fontsize=9)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    fig.tight_layout()
    tmp = path + ".tmp.png"
    fig.savefig(tmp)
    plt.close(fig)
    os.replace(tmp, path)


def draw_all(points: pd.DataFrame, design: list[str], out: str, title: str) -> list[str]:
    """A map per study parameter with more than one value; returns the file names."""
    drawn: list[str] = []
    for name in design:
        if name not in points or points[name].nunique() < 2:
            continue
        part = _slice(points, design, name)
        file = "map_" + "".join(c if c.isalnum() or c in "._-" else "_" for c in name) + ".png"
        fixed = ", ".join(f"{o} = {part[o].iloc[0]}" for o in design if o != name and o in part)
        label = f"{title}\nregimes, {name} x Omega_I" + (f"\n({fixed})" if fixed else "")
        draw_map(part, name, os.path.join(out, file), label)
        drawn.append(file)
    return drawn



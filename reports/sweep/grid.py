"""The geometry of a sweep's grid as drawn: axis values in display units, cell edges, panels.

The map is drawn over the first two grid inputs; a third input with few values gives one
panel per value, any other input is held at its first value.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from reports.sweep.source import GridPoint, Sweep
from reports.units import label, number, scale, unit

MAX_PANELS = 4  # a third input with at most this many values: one panel per value
LOG_RATIO = 20.0  # positive values spanning this ratio (3 or more of them): a log axis


def shown(name: str, value: float) -> str:
    """A grid value in its display unit: '150 kN'."""
    u = unit(name)
    return number(value * scale(name)) + (f" {u}" if u else "")


def axis_values(sweep: Sweep, name: str) -> list[float]:
    """The distinct values of a grid input, ascending, in display units."""
    return sorted({v * scale(name) for v in sweep.axes[name]})


def is_log(values: list[float]) -> bool:
    return len(values) >= 3 and values[0] > 0 and values[-1] / values[0] >= LOG_RATIO


def edges(values: list[float], log: bool) -> np.ndarray:
    """Cell edges around ascending values: midpoints (geometric on a log axis), ends mirrored."""
    v = np.log(values) if log else np.asarray(values, dtype=float)
    if len(v) == 1:
        half = 0.1 * abs(v[0]) if log or v[0] != 0 else 0.5
        half = half or 0.5
        e = np.array([v[0] - half, v[0] + half])
    else:
        mid = 0.5 * (v[1:] + v[:-1])
        e = np.concatenate([[2 * v[0] - mid[0]], mid, [2 * v[-1] - mid[-1]]])
    return np.exp(e) if log else e


@dataclass(frozen=True)
class Axis:
    name: str
    values: list[float]  # display units, ascending, distinct
    log: bool

    @property
    def edges(self) -> np.ndarray:
        return edges(self.values, self.log)

    @property
    def label(self) -> str:
        inner = ", ".join(p for p in (unit(self.name), "log scale" if self.log else "") if p)
        return label(self.name) + (f" ({inner})" if inner else "")

    @property
    def is_speed(self) -> bool:
        return self.name == "rotary_speed_rpm"

    @property
    def is_vard(self) -> bool:
        return self.name == "vard_frequency_hz"


def axis(sweep: Sweep, name: str) -> Axis:
    values = axis_values(sweep, name)
    return Axis(name, values, is_log(values))


@dataclass(frozen=True)
class Panel:
    """The grid points drawn in one panel, keyed by their (x, y) display values."""

    title: str
    x: Axis
    y: Axis | None  # None: a one-input grid (a line plot)
    cells: dict[tuple[float, float | None], GridPoint]

    def row(self, along: str, value: float) -> list[GridPoint]:
        """The panel's grid points whose `along` input ('x' or 'y') has display value `value`."""
        i = 0 if along == "x" else 1
        return [gp for key, gp in self.cells.items() if key[i] == value]

    @property
    def grid_points(self) -> list[GridPoint]:
        return list(self.cells.values())


def _key(gp: GridPoint, x: Axis, y: Axis | None) -> tuple[float, float | None]:
    yv = None if y is None else gp.inputs[y.name] * scale(y.name)
    return gp.inputs[x.name] * scale(x.name), yv


def panels(sweep: Sweep) -> tuple[list[Panel], str]:
    """The panels of the map, and a note of any input held at its first value."""
    names = sweep.inputs
    x = axis(sweep, names[0])
    y = axis(sweep, names[1]) if len(names) > 1 else None
    rest = names[2:]
    split = rest[0] if rest and len(set(sweep.axes[rest[0]])) <= MAX_PANELS else None
    fixed = {n: sweep.axes[n][0] for n in rest if n != split}
    note = ", ".join(f"{label(n)} at its first value {shown(n, v)}" for n, v in fixed.items())
    chosen = [gp for gp in sweep.grid_points if all(gp.inputs[n] == v for n, v in fixed.items())]
    splits = list(dict.fromkeys(sweep.axes[split])) if split else [None]
    out = []
    for value in splits:
        cells: dict = {}
        for gp in chosen:
            if split is None or gp.inputs[split] == value:
                cells.setdefault(_key(gp, x, y), gp)  # a repeated grid value: its first point
        title = "" if split is None else f"{label(split)} {shown(split, value)}"
        out.append(Panel(title, x, y, cells))
    return out, note

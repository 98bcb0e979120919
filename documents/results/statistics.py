"""The statistics of a sample of severities, as optimization and sweep results state them,
and the grid points of a sweep they are taken over: the grid's product, first input
outermost, each grid point's points its samples in a row."""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from typing import Annotated

import numpy as np

from documents.results.base import Document
from documents.results.base import described as _


class SeverityStatistics(Document):
    """Of the points of a sample that simulated (numpy's linear percentile rule)."""

    count: Annotated[int, _("Points that simulated (count).")]
    failed: Annotated[int, _("Points that did not (count).")]
    mean_n: Annotated[float | None, _("Mean severity, N; null: none simulated.")]
    p50_n: Annotated[float | None, _("Median severity, N.")]
    p90_n: Annotated[float | None, _("90th percentile of the severity, N.")]
    worst_n: Annotated[float | None, _("Largest severity, N.")]


def statistics(severities: list[float | None]) -> dict:
    """Mean, p50, p90 and worst contact severity (N) of the points that simulated."""
    values = np.array([s for s in severities if s is not None], dtype=float)
    if values.size == 0:
        return {
            "count": 0,
            "failed": len(severities),
            "mean_n": None,
            "p50_n": None,
            "p90_n": None,
            "worst_n": None,
        }
    return {
        "count": int(values.size),
        "failed": len(severities) - int(values.size),
        "mean_n": float(values.mean()),
        "p50_n": float(np.percentile(values, 50)),
        "p90_n": float(np.percentile(values, 90)),
        "worst_n": float(values.max()),
    }


def vibration_statistics(severities: list[float | None]) -> dict:
    """Mean, p50, p90 and worst vibration severity (N), keyed `vibration_mean_n` and so on:
    in an inclined hole the contact severity includes the resting wall force, this does not."""
    stats = statistics(severities)
    return {f"vibration_{k}": stats[k] for k in ("mean_n", "p50_n", "p90_n", "worst_n")}


def grid_product(axes: dict[str, list[float]]) -> list[dict[str, float]]:
    """The inputs of every grid point: the axes' full product, the first input outermost
    (one grid point without inputs when there are no axes)."""
    return [dict(zip(axes, values, strict=True)) for values in itertools.product(*axes.values())]


def grid_groups(points: Sequence, per: int) -> list[Sequence]:
    """The points of each grid point, in order: `per` (its samples) in a row."""
    return [points[i : i + per] for i in range(0, len(points), per)]


def grid_statistics(axes: dict[str, list[float]], points: Sequence[dict], per: int) -> list[dict]:
    """Per grid point, over its `per` points (summaries with a `contact_severity_n` and a
    `vibration_severity_n`, None where they did not simulate): its grid inputs and the
    statistics of both severities (GridPointStatistics' fields)."""
    return [
        {
            "grid_point": inputs,
            **statistics([p.get("contact_severity_n") for p in group]),
            **vibration_statistics([p.get("vibration_severity_n") for p in group]),
        }
        for inputs, group in zip(grid_product(axes), grid_groups(points, per), strict=True)
    ]

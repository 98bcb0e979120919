"""The sweep result (`bha sweep`, results/sweep.py SweepResult) as the report views it.

Points are in the request's order: the grid's product (first input outermost), each grid
point at every Monte Carlo sample (the result model checks it). The report shows the contact
severity, or, when any point is in an inclined hole, the vibration severity (the resting
wall force left out). A grid point is safe when every one of its points simulated, stayed
free of it (below SAFE_SEVERITY_N) and met every resonance margin. The view reads the
validated result's JSON form.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from documents.results.statistics import grid_groups, grid_product, grid_statistics
from documents.results.sweep import SweepResult

SAFE_SEVERITY_N = 1.0  # a point's shown severity (N) below this: contact- or vibration-free
FAMILIES = ("axial", "lateral")
STATISTICS = ("mean_n", "p50_n", "p90_n", "worst_n")
VIBRATION_STATISTICS = tuple(f"vibration_{k}" for k in STATISTICS)  # results/statistics.py


@dataclass(frozen=True)
class Measure:
    """The severity a sweep report shows (N): a point's field and how it is named."""

    key: str
    words: str
    short: str  # beside `free`
    free: str  # a point below SAFE_SEVERITY_N
    meaning: str

    def rule(self, every: str = "") -> str:
        """'contact-free (severity below 1 N)', `every` before the parenthesis closes."""
        return f"{self.free} ({self.short} below {SAFE_SEVERITY_N:g} N{every})"


CONTACT = Measure(
    "contact_severity_n",
    "contact severity",
    "severity",
    "contact-free",
    "window mean of the summed wall contact force",
)
VIBRATION = Measure(
    "vibration_severity_n",
    "vibration severity",
    "vibration severity",
    "vibration-free",
    "window mean of the summed |F − F_static|, the wall force that changes about the static state",
)


def simulated(point: dict) -> bool:
    """A point with a contact severity (it parsed and its integration finished)."""
    return bool(point.get("success")) and point.get("contact_severity_n") is not None


def point_safe(point: dict, measure: Measure) -> bool:
    return (
        simulated(point)
        and point[measure.key] < SAFE_SEVERITY_N
        and point.get("resonance_satisfied") is True
    )


@dataclass(frozen=True)
class GridPoint:
    """One grid point and its points (one per sample; one point without samples)."""

    index: int
    inputs: dict[str, float]  # the grid inputs only (empty for a sample-only sweep)
    points: tuple[dict, ...]
    statistics: dict  # count, failed, and the measure's mean_n, p50_n, p90_n, worst_n
    measure: Measure

    @property
    def severities(self) -> list[float]:
        return [float(p[self.measure.key]) for p in self.points if simulated(p)]

    @property
    def severity(self) -> float | None:
        """The map's value (N): the point's severity, or the p90 over its samples."""
        if len(self.points) == 1:
            return self.severities[0] if self.severities else None
        return self.statistics.get("p90_n")

    @property
    def state(self) -> str:
        """'ok', 'partial' (some samples did not simulate), 'invalid' or 'failed'."""
        count = len(self.severities)
        if count == len(self.points):
            return "ok"
        if count:
            return "partial"
        return "invalid" if all(p["status"] == "invalid" for p in self.points) else "failed"

    @property
    def free(self) -> bool:
        """Every point simulated, its shown severity below SAFE_SEVERITY_N."""
        return self.state == "ok" and max(self.severities) < SAFE_SEVERITY_N

    @property
    def bit_side_force_n(self) -> float | None:
        """The static bit side force (N, + builds angle), the mean over the samples."""
        forces = [p["bit_side_force_n"] for p in self.points if simulated(p)]
        forces = [float(f) for f in forces if f is not None]
        return float(np.mean(forces)) if forces else None

    @property
    def margins_met(self) -> bool:
        return all(p.get("resonance_satisfied") is True for p in self.points)

    @property
    def safe(self) -> bool:
        return self.free and self.margins_met

    def frequencies(self, family: str) -> list[float]:
        """The checked natural frequencies (Hz) of a family, averaged over the samples."""
        rows = [
            p["natural_frequencies_hz"][family]
            for p in self.points
            if p.get("natural_frequencies_hz")
        ]
        if not rows:
            return []
        count = min(len(r) for r in rows)
        return [float(np.mean([r[i] for r in rows])) for i in range(count)]


@dataclass(frozen=True)
class Sweep:
    """What a sweep report is made of."""

    name: str
    case: dict  # the base case document
    axes: dict[str, list[float]]  # grid inputs and values, request order
    samples: dict | None
    points: tuple[dict, ...]
    grid_points: tuple[GridPoint, ...]
    work: dict
    measure: Measure
    kind: str = "sweep"
    units: str = "si"  # the tables' units: "si", or "field" (field unit first, SI after)

    @property
    def inputs(self) -> list[str]:
        return list(self.axes)

    @property
    def sampled_inputs(self) -> list[str]:
        return list((self.samples or {}).get("distributions") or {})

    @property
    def per_grid_point(self) -> int:
        return int(self.samples["count"]) if self.samples else 1

    @property
    def simulated(self) -> list[dict]:
        return [p for p in self.points if simulated(p)]

    @property
    def required_margin(self) -> float:
        return float(self.case.get("resonance", {}).get("margin", 0.1))

    @property
    def harmonics(self) -> list[int]:
        return sorted({int(k) for k in self.case.get("resonance", {}).get("rotary_harmonics", [])})

    @property
    def shows_vibration(self) -> bool:
        """Some point is in an inclined hole: the report shows the vibration severity."""
        return self.measure is VIBRATION

    def value_label(self) -> str:
        """What the map shows, in words."""
        if self.samples:
            return f"p90 {self.measure.words} over the samples"
        return self.measure.words


def _measure(result: SweepResult) -> Measure:
    """VIBRATION when some point is in an inclined hole and every simulated one has it."""
    inclined = result.input.wellbore.inclination_deg > 0 or any(
        v > 0 for v in result.grid.get("inclination_deg", ())
    )
    ran = [p for p in result.points if p.success and p.contact_severity_n is not None]
    has = all(p.vibration_severity_n is not None for p in ran)
    return VIBRATION if inclined and has else CONTACT


def _statistics(doc: dict, per: int, measure: Measure) -> list[dict]:
    """The measure's statistics per grid point: the document's, else those of its points
    (a sweep without a sample, or one written before the vibration statistics)."""
    stats = doc["statistics"]
    if stats is not None and measure is CONTACT:
        return stats
    if stats is None or any(s[VIBRATION_STATISTICS[0]] is None and s["count"] for s in stats):
        stats = grid_statistics(doc["grid"], doc["points"], per)
    keys = STATISTICS if measure is CONTACT else VIBRATION_STATISTICS
    return [
        {"count": s["count"], "failed": s["failed"]}
        | dict(zip(STATISTICS, (s[k] for k in keys), strict=True))
        for s in stats
    ]


def read_sweep(result: SweepResult, units: str = "si") -> Sweep:
    """The report's view of a sweep result, its tables in `units`."""
    doc = result.to_dict()
    axes = doc["grid"]
    per = result.samples.count if result.samples else 1
    points = doc["points"]
    measure = _measure(result)
    stats = _statistics(doc, per, measure)
    grid_points = tuple(
        GridPoint(i, inputs, tuple(group), stats[i], measure)
        for i, (inputs, group) in enumerate(
            zip(grid_product(axes), grid_groups(points, per), strict=True)
        )
    )
    return Sweep(
        result.case,
        doc["input"],
        axes,
        doc["samples"],
        tuple(points),
        grid_points,
        doc["work"],
        measure,
        units=units,
    )

"""The sweep result document (`bha sweep`, sweeps/run.py run_sweep) as a checked view.

Points are in the request's order: the grid's product (first input outermost), each grid
point at every Monte Carlo sample. The report shows the contact severity, or, when any point
is in an inclined hole, the vibration severity (the resting wall force left out). A grid
point is safe when every one of its points simulated, stayed free of it (below
SAFE_SEVERITY_N) and met every resonance margin. Only what a report reads is checked, with a
one-line `ReportError` naming the field; the vibration fields are optional (older documents).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from numbers import Real

import numpy as np

from reports.source import ReportError, check_case, need

SAFE_SEVERITY_N = 1.0  # a point's shown severity (N) below this: contact- or vibration-free
SWEEP_KEYS = ("case", "input", "grid", "samples", "points", "work")
FAMILIES = ("axial", "lateral")
STATISTICS = ("mean_n", "p50_n", "p90_n", "worst_n")
VIBRATION_STATISTICS = tuple(f"vibration_{k}" for k in STATISTICS)  # sweeps/run.py's keys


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


def is_sweep(doc) -> bool:
    return isinstance(doc, dict) and doc.get("kind") == "sweep"


def percentiles(values: list[float]) -> dict:
    """Mean, p50, p90 and worst (N) as sweeps/run.py states them (numpy's linear rule)."""
    a = np.asarray(values, dtype=float)
    if a.size <= 1:  # none, or one (a grid point without samples): no numpy needed
        v = float(a[0]) if a.size else None
        return {"mean_n": v, "p50_n": v, "p90_n": v, "worst_n": v}
    return {
        "mean_n": float(a.mean()),
        "p50_n": float(np.percentile(a, 50)),
        "p90_n": float(np.percentile(a, 90)),
        "worst_n": float(a.max()),
    }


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


def _numbers(values, path: str) -> list[float]:
    if not isinstance(values, list) or not values:
        raise ReportError(f"{path}: must be a non-empty list of numbers")
    for i, v in enumerate(values):
        if not isinstance(v, Real) or isinstance(v, bool) or not math.isfinite(v):
            raise ReportError(f"{path}[{i}]: must be a number")
    return [float(v) for v in values]


def _check_point(point, where: str, expected: dict[str, float]) -> None:
    if not isinstance(point, dict):
        raise ReportError(f"{where}: must be an object")
    inputs = need(point, "inputs", dict, where)
    for name, value in expected.items():
        got = inputs.get(name)
        if got != value:
            raise ReportError(
                f"{where}.inputs.{name}: {got} where the grid's order puts {value} "
                "(points are the grid's product, first input outermost, then the samples)"
            )
    if not isinstance(point.get("success"), bool):
        raise ReportError(f"{where}.success: must be true or false")
    need(point, "status", str, where)
    if point["status"] == "invalid":
        return
    if point["success"]:
        need(point, "contact_severity_n", Real, where)
        for key in (VIBRATION.key, "bit_side_force_n"):  # optional: older documents
            if point.get(key) is not None:
                need(point, key, Real, where)
        if not isinstance(point.get("resonance_satisfied"), bool):
            raise ReportError(f"{where}.resonance_satisfied: must be true or false")
    if point.get("natural_frequencies_hz") is not None:
        for family in FAMILIES:
            _numbers_or_empty(need(point, f"natural_frequencies_hz.{family}", list, where), where)
    binding = point.get("binding_margin")
    if binding is not None:
        need(point, "binding_margin", dict, where)
        for key in ("mode", "excitation"):
            need(binding, key, str, f"{where}.binding_margin")
        for key in ("margin", "required"):
            need(binding, key, Real, f"{where}.binding_margin")
        if not isinstance(binding.get("satisfied"), bool):
            raise ReportError(f"{where}.binding_margin.satisfied: must be true or false")


def _numbers_or_empty(values: list, where: str) -> None:
    if any(not isinstance(v, Real) or isinstance(v, bool) for v in values):
        raise ReportError(f"{where}.natural_frequencies_hz: must hold numbers (Hz)")


def _check_samples(samples) -> None:
    if samples is None:
        return
    need({"samples": samples}, "samples", dict)
    count = need(samples, "count", Real, "samples")
    if isinstance(count, float) or count < 1:
        raise ReportError("samples.count: must be a whole number of at least 1")
    need(samples, "distributions", dict, "samples")
    for name, d in samples["distributions"].items():
        if d is not None:
            need(d, "kind", str, f"samples.distributions.{name}")


def _measure(case: dict, axes: dict[str, list[float]], points: list[dict]) -> Measure:
    """VIBRATION when some point is in an inclined hole and every simulated one has it."""
    base = case["wellbore"].get("inclination_deg")
    if base is not None:
        need(case, "wellbore.inclination_deg", Real, "input")
    inclined = (base or 0) > 0 or any(v > 0 for v in axes.get("inclination_deg", ()))
    ran = [p for p in points if simulated(p)]
    has = all(p.get(VIBRATION.key) is not None for p in ran)
    return VIBRATION if inclined and has else CONTACT


def _computed(groups: list[tuple[dict, ...]], measure: Measure) -> list[dict]:
    return [
        {
            "count": len(ok := [p[measure.key] for p in g if simulated(p)]),
            "failed": len(g) - len(ok),
            **percentiles(ok),
        }
        for g in groups
    ]


def _statistics(
    doc: dict, grid: list[dict], groups: list[tuple[dict, ...]], measure: Measure
) -> list[dict]:
    """The document's statistics of the measure per grid point, else those of its points."""
    stats = doc.get("statistics")
    if stats is None:
        return _computed(groups, measure)
    need(doc, "statistics", list)
    if len(stats) != len(grid):
        raise ReportError(
            f"statistics: {len(stats)} entries, expected one per grid point ({len(grid)})"
        )
    for i, s in enumerate(stats):
        where = f"statistics[{i}]"
        if not isinstance(s, dict):
            raise ReportError(f"{where}: must be an object")
        for key in ("count", "failed"):
            need(s, key, Real, where)
        for key in (*STATISTICS, *VIBRATION_STATISTICS):
            if s.get(key) is not None:
                need(s, key, Real, where)
    if measure is CONTACT:
        return stats
    if any(k not in s for s in stats for k in VIBRATION_STATISTICS):  # older documents
        return _computed(groups, measure)
    return [
        {"count": s["count"], "failed": s["failed"]}
        | dict(zip(STATISTICS, (s[k] for k in VIBRATION_STATISTICS), strict=True))
        for s in stats
    ]


def read_sweep(doc: dict) -> Sweep:
    """The checked view of a sweep result document; ReportError for a malformed one."""
    for key in SWEEP_KEYS:
        if key not in doc:
            raise ReportError(
                f"{key}: missing (a sweep result document has {', '.join(SWEEP_KEYS)})"
            )
    name = need(doc, "case", str)
    case = need(doc, "input", dict)
    check_case(case, "input")
    grid = need(doc, "grid", dict)
    axes = {k: _numbers(v, f"grid.{k}") for k, v in grid.items()}
    combos = [dict(zip(axes, vs, strict=True)) for vs in itertools.product(*axes.values())]
    per = 1
    if doc["samples"] is not None:
        _check_samples(doc["samples"])
        per = int(doc["samples"]["count"])
    points = need(doc, "points", list)
    shape = " × ".join(str(len(v)) for v in axes.values()) or "no grid"
    if len(points) != len(combos) * per:
        raise ReportError(
            f"points: {len(points)} points, expected {len(combos) * per} "
            f"(grid {shape}, {per} sample(s) each)"
        )
    for i, p in enumerate(points):
        _check_point(p, f"points[{i}]", combos[i // per])
    groups = [tuple(points[i * per : (i + 1) * per]) for i in range(len(combos))]
    measure = _measure(case, axes, points)
    stats = _statistics(doc, combos, groups, measure)
    work = need(doc, "work", dict)
    grid_points = tuple(
        GridPoint(i, combos[i], groups[i], stats[i], measure) for i in range(len(combos))
    )
    return Sweep(name, case, axes, doc["samples"], tuple(points), grid_points, work, measure)

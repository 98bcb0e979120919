"""The sweep result (`bha sweep`, sweeps/run.py): every point of the grid and the sample,
in the request's order, and the sample's statistics per grid point."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import ValidationError, model_validator

from documents.base import field_error
from documents.case import Case
from documents.requests.sweep import Samples
from documents.results.base import KIND, Document, SiUnits
from documents.results.base import described as _
from documents.results.simulation import BitForce, ResonanceMargin
from documents.results.statistics import SeverityStatistics, grid_product


class PointContact(Document):
    span: Annotated[int, _("Span index from the bit (0-based).")]
    mean_force_n: Annotated[float, _("Window mean of the span's contact force, N.")]
    static_force_n: Annotated[float, _("Summed static (resting) Hertz force, N.")]
    vibration_severity_n: Annotated[float, _("Window mean of the summed |F - F_static|, N.")]
    peak_force_n: Annotated[float, _("Largest total contact force of the span, N.")]
    contact_time_fraction: Annotated[float, _("Share of the window in contact (ratio, 0-1).")]


class CheckedFrequencies(Document):
    """The natural frequencies the resonance check covers (its `modes` of each family)."""

    axial: Annotated[list[float], _("Axial, ascending, Hz.")]
    lateral: Annotated[list[float], _("Lateral, one per mode, ascending, Hz.")]


class SweepPoint(Document):
    """One point: its inputs and the summary of its simulation (or why it has none)."""

    inputs: Annotated[dict[str, float], _("The swept and sampled inputs, each in its unit.")]
    success: Annotated[bool, _("The point's case was valid and its integration finished.")]
    status: Annotated[
        str,
        _(
            "ok, invalid (the case was refused), not_run (the sweep's time limit came first) "
            "or why the run failed."
        ),
    ]
    error: Annotated[str | None, _("Why the point has no result (text); null when it has.")]
    contact_severity_n: Annotated[float | None, _("Sum of the spans' mean contact force, N.")] = (
        None
    )
    vibration_severity_n: Annotated[float | None, _("Sum of the spans' vibration severity, N.")] = (
        None
    )
    bit_side_force_n: Annotated[
        float | None, _("Static bit side force, N, positive toward the high side.")
    ] = None
    contact: Annotated[list[PointContact], _("Per span contact summary.")] = []
    bit_force: Annotated[BitForce | None, _("Static and dynamic bit force, N.")] = None
    natural_frequencies_hz: Annotated[
        CheckedFrequencies | None, _("The checked natural frequencies, Hz.")
    ] = None
    resonance_satisfied: Annotated[bool | None, _("Every resonance margin is met.")] = None
    binding_margin: Annotated[ResonanceMargin | None, _("The smallest margin.")] = None
    build_s: Annotated[float | None, _("Model build time in its worker, s.")] = None


class GridPointStatistics(SeverityStatistics):
    """The contact severity's statistics over one grid point's samples, and the vibration
    severity's under `vibration_` names (N)."""

    grid_point: Annotated[dict[str, float], _("The grid inputs of the point, each in its unit.")]
    vibration_mean_n: Annotated[float | None, _("Mean vibration severity, N.")] = None
    vibration_p50_n: Annotated[float | None, _("Median vibration severity, N.")] = None
    vibration_p90_n: Annotated[float | None, _("90th percentile of it, N.")] = None
    vibration_worst_n: Annotated[float | None, _("Largest vibration severity, N.")] = None


class SweepWork(Document):
    points: Annotated[int, _("Points evaluated (count).")]
    invalid_or_failed: Annotated[int, _("Points without a result, not_run included (count).")]
    not_run: Annotated[int, _("Points not run: the sweep's time limit came first (count).")] = 0
    executor: Annotated[str, _("Where the points ran: serial, process pool or dask (text).")]
    workers: Annotated[int, _("Workers of the executor (count).")]
    wall_time_s: Annotated[float, _("Wall time of the sweep, s.")]


class SweepResult(Document):
    kind: Annotated[Literal["sweep"], _(KIND)] = "sweep"
    units: SiUnits = "si"
    case: Annotated[str, _("The base case's name (text).")]
    input: Annotated[Case, _("The base case document, SI.")]
    grid: Annotated[
        dict[str, list[float]], _("The grid inputs and their values, in the request's order.")
    ]
    samples: Annotated[Samples | None, _("The Monte Carlo sample of the request; null: none.")]
    points: Annotated[
        list[SweepPoint],
        _("Every point: the grid's product (first input outermost), each at every sample."),
    ]
    statistics: Annotated[
        list[GridPointStatistics] | None, _("Per grid point, over its samples; null: no sample.")
    ]
    work: Annotated[SweepWork, _("Work counters.")]

    @model_validator(mode="after")
    def _points_in_grid_order(self) -> SweepResult:
        """One point per grid point and sample, the grid's product in order; one statistics
        entry per grid point."""
        combos = grid_product(self.grid)
        per = self.samples.count if self.samples else 1
        errors = []
        if len(self.points) != len(combos) * per:
            shape = " × ".join(str(len(v)) for v in self.grid.values()) or "no grid"
            message = (
                f"{len(self.points)} points, expected {len(combos) * per} (grid {shape}, "
                f"{per} sample(s) each)"
            )
            errors.append(field_error("sweep_points", message, ("points",), len(self.points)))
        else:
            errors += _out_of_order(self.points, combos, per)
        if self.statistics is not None and len(self.statistics) != len(combos):
            message = f"{len(self.statistics)} entries, expected one per grid point ({len(combos)})"
            errors.append(field_error("sweep_statistics", message, ("statistics",), None))
        if errors:
            raise ValidationError.from_exception_data(type(self).__name__, errors[:1])
        return self


def _out_of_order(points: list[SweepPoint], combos: list[dict], per: int) -> list:
    for i, point in enumerate(points):
        for name, value in combos[i // per].items():
            got = point.inputs.get(name)
            if got != value:
                message = (
                    f"{got} where the grid's order puts {value} (the grid's product, first "
                    "input outermost, then the samples)"
                )
                return [field_error("sweep_order", message, ("points", i, "inputs", name), got)]
    return []

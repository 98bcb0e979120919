"""The optimize request document (pydantic v2): case, design variables, constraints, options."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, ValidationError, model_validator

from documents.base import SchemaModel, field_error
from documents.case import MAX_HARMONIC, Case
from documents.quantities import Bound, InUnits, Measure
from documents.requests.sweep import Distribution, Distributions
from documents.results.units import UNITS_DESCRIPTION, Units


class Bounds(SchemaModel):
    min: Bound = Field(description="Lower bound, in the variable's unit.")
    max: Bound = Field(description="Upper bound, in the variable's unit.")

    @model_validator(mode="after")
    def _ordered(self):
        if not self.min < self.max:
            raise ValueError(f"min must be below max ({self.min} >= {self.max})")
        return self


class PositiveBounds(Bounds):
    min: Bound = Field(gt=0, description="Lower bound, in the variable's unit (> 0).")


class StabilizerBounds(Bounds):
    stabilizer: int = Field(ge=0, description="Stabilizer index, counted from the bit (0-based).")
    min: Bound = Field(gt=0, description="Lowest centre height above the bit, m.")
    max: Bound = Field(gt=0, description="Highest centre height above the bit, m.")


class SideForceWindow(SchemaModel):
    min: Bound | None = Field(
        default=None, description="Least bit side force, N (positive toward the high side)."
    )
    max: Bound | None = Field(
        default=None, description="Largest bit side force, N (positive toward the high side)."
    )

    @model_validator(mode="after")
    def _window(self):
        if self.min is None and self.max is None:
            raise ValueError("give min, max or both")
        if self.min is not None and self.max is not None and not self.min < self.max:
            raise ValueError(f"min must be below max ({self.min} >= {self.max})")
        return self


class Variables(SchemaModel):
    shock_sub_stiffness_n_m: Annotated[PositiveBounds | None, InUnits] = Field(
        default=None, description="Shock-sub axial stiffness bounds, N/m."
    )
    vard_frequency_hz: Annotated[PositiveBounds | None, InUnits] = Field(
        default=None, description="VARD force frequency bounds, Hz."
    )
    stabilizer_positions_m: Annotated[list[StabilizerBounds], InUnits] = Field(
        default_factory=list,
        description="Stabilizer centre heights above the bit (m); the collars beside it "
        "lengthen and shorten so the string length is unchanged.",
    )


class Constraints(SchemaModel):
    resonance_margin: float = Field(
        default=0.10, gt=0, lt=1, description="Relative distance from every excitation (ratio)."
    )
    resonance_modes: int = Field(
        default=4, ge=1, le=20, description="Axial and lateral modes held clear (count)."
    )
    rotary_harmonics: list[Annotated[int, Field(ge=1, le=MAX_HARMONIC)]] = Field(
        default_factory=lambda: [1, 2, 3],
        min_length=1,
        max_length=MAX_HARMONIC,
        description="Multiples k of the rotary speed that excite (1 to 50, count).",
    )
    min_bit_dynamic_amplitude_n: Measure | None = Field(
        default=None, ge=0, description="Smallest VARD harmonic amplitude of the bit force, N."
    )
    min_stabilizer_spacing_m: Measure = Field(
        default=3.0, gt=0, description="Smallest distance between neighbouring supports, m."
    )
    bit_side_force_n: Annotated[SideForceWindow | None, InUnits] = Field(
        default=None,
        description="Window of the static side force at the bit, N, positive toward the high "
        "side: the BHA's tendency (positive builds angle, negative drops it; a window about "
        "0 holds it).",
    )


class Options(SchemaModel):
    max_iterations: int = Field(
        default=100, ge=1, le=1000, description="IPOPT iterations per run on the surrogate."
    )
    starts: int = Field(
        default=8,
        ge=1,
        le=64,
        description="Screened designs that meet the constraints, simulated in full before "
        "the surrogate's first fit, besides the baseline (count; fewer when fewer meet them).",
    )
    max_evaluations: int = Field(
        default=40,
        ge=2,
        le=500,
        description="Most full simulations of the search, the baseline's included (count).",
    )
    seed: int = Field(
        default=0, ge=0, lt=2**63, description="Seed of the start points after the first (>= 0)."
    )
    time_limit_s: float | None = Field(
        default=None,
        gt=0,
        description="Wall time the optimization may take, s: past it the search stops between "
        "simulations and the best design so far is the result (status time_limit); null: "
        "none (the service's own limit still holds).",
    )


class Uncertainty(SchemaModel):
    """What the design must be robust to: the formation and mud (the sweeps' distributions)
    and where the stabilizers really land. The same draws serve every design (common random
    numbers), so designs are compared on one sample."""

    count: int = Field(default=8, ge=1, le=64, description="Samples per design (count).")
    seed: int = Field(default=0, ge=0, lt=2**63, description="Seed of the sample (>= 0).")
    distributions: Distributions = Field(
        default_factory=Distributions, description="Distribution of each uncertain input."
    )
    stabilizer_placement_m: Annotated[Distribution | None, InUnits] = Field(
        default=None,
        description="Offset of each moved stabilizer's centre from its design height, m, "
        "drawn for each stabilizer apart (e.g. uniform -0.3 to 0.3).",
    )
    statistic: Literal["mean", "p90"] = Field(
        default="p90",
        description="What is minimised: the sample's mean or 90th percentile of the "
        "objective's severity (text).",
    )
    margins: Literal["every_sample", "nominal"] = Field(
        default="every_sample",
        description="Resonance margins, spacing and bit-force floor met at every sample, or "
        "at the nominal case only (text).",
    )


class OptimizeRequest(SchemaModel):
    case: Case = Field(description="The baseline case document.")
    objective: Literal["vibration_severity", "contact_severity"] = Field(
        default="vibration_severity",
        description="What is minimised: the full simulation's vibration severity (the wall "
        "force that changes about the static state; in a vertical well the contact "
        "severity) or its contact severity (the whole wall force, resting included) (text).",
    )
    variables: Variables = Field(description="Design variables and their bounds.")
    constraints: Constraints = Field(default_factory=Constraints, description="Design constraints.")
    options: Options = Field(default_factory=Options, description="Solver options.")
    uncertainty: Uncertainty | None = Field(
        default=None,
        description="Robust design: minimise a statistic of the severity over a sample "
        "(null: the nominal case's severity).",
    )
    units: Units = Field(default="si", description="The result's units: " + UNITS_DESCRIPTION)

    @model_validator(mode="after")
    def _consistent(self):
        errors = self._design_errors()
        if errors:
            raise ValidationError.from_exception_data(type(self).__name__, errors)
        return self

    def _design_errors(self) -> list:
        v, kinds = self.variables, [c.kind for c in self.case.string]
        errors = []
        if (
            v.shock_sub_stiffness_n_m is None
            and v.vard_frequency_hz is None
            and not (v.stabilizer_positions_m)
        ):
            errors.append(
                field_error(
                    "no_variable", "choose at least one design variable", ("variables",), None
                )
            )
        if v.shock_sub_stiffness_n_m is not None and "shock_sub" not in kinds:
            errors.append(
                field_error(
                    "no_shock_sub",
                    "the case has no shock sub",
                    ("variables", "shock_sub_stiffness_n_m"),
                    None,
                )
            )
        if v.vard_frequency_hz is not None and "vard_tool" not in kinds:
            errors.append(
                field_error(
                    "no_vard_tool",
                    "the case has no VARD tool",
                    ("variables", "vard_frequency_hz"),
                    None,
                )
            )
        u = self.uncertainty
        if u is not None:
            drawn = u.distributions.model_dump(exclude_none=True)
            if not drawn and u.stabilizer_placement_m is None:
                errors.append(
                    field_error(
                        "nothing_uncertain",
                        "name a distribution or a stabilizer placement",
                        ("uncertainty",),
                        None,
                    )
                )
            if u.stabilizer_placement_m is not None and not v.stabilizer_positions_m:
                errors.append(
                    field_error(
                        "no_stabilizer_variable",
                        "no stabilizer position is a design variable",
                        ("uncertainty", "stabilizer_placement_m"),
                        None,
                    )
                )
            placement = u.stabilizer_placement_m
            if placement is not None and placement.kind == "lognormal":
                errors.append(
                    field_error(
                        "signed_offset",
                        "a placement offset is signed (above or below the design height): "
                        "uniform or normal, not lognormal (its draws are all positive)",
                        ("uncertainty", "stabilizer_placement_m", "kind"),
                        "lognormal",
                    )
                )
        stabs = [i for i, k in enumerate(kinds) if k == "stabilizer"]
        seen: set[int] = set()
        for n, s in enumerate(v.stabilizer_positions_m):
            loc = ("variables", "stabilizer_positions_m", n, "stabilizer")
            if s.stabilizer >= len(stabs):
                errors.append(
                    field_error(
                        "no_such_stabilizer",
                        f"the case has {len(stabs)} stabilizers (0-based)",
                        loc,
                        s.stabilizer,
                    )
                )
                continue
            if s.stabilizer in seen:
                errors.append(
                    field_error("duplicate_stabilizer", "listed twice", loc, s.stabilizer)
                )
            seen.add(s.stabilizer)
            i = stabs[s.stabilizer]
            if i + 1 >= len(kinds) or kinds[i - 1] != "collar" or kinds[i + 1] != "collar":
                errors.append(
                    field_error(
                        "stabilizer_cannot_move",
                        "this stabilizer cannot move: it needs a collar on both sides to "
                        "lengthen and shorten",
                        loc,
                        s.stabilizer,
                    )
                )
        return errors

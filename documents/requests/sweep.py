"""The sweep request document (pydantic v2): a case, a grid of inputs and/or a Monte Carlo
sample of uncertain ones."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, ValidationError, model_validator

from documents.base import SchemaModel, field_error
from documents.case import Case
from documents.quantities import Bound, InUnits, Measure
from documents.results.units import UNITS_DESCRIPTION, Units

MAX_POINTS = 100_000


Values = Annotated[list[Measure], Field(min_length=1, max_length=1000)]


class Grid(SchemaModel):
    """Values of each swept input; the full product is evaluated."""

    rotary_speed_rpm: Values | None = Field(default=None, description="Rotary speeds, rpm.")
    weight_on_bit_n: Values | None = Field(default=None, description="Weights on bit, N.")
    vard_frequency_hz: Values | None = Field(default=None, description="VARD frequencies, Hz.")
    vard_force_amplitude_n: Values | None = Field(
        default=None, description="VARD force amplitudes, N."
    )
    shock_sub_stiffness_n_m: Values | None = Field(
        default=None, description="Shock-sub axial stiffnesses, N/m."
    )
    inclination_deg: Values | None = Field(
        default=None,
        description="Hole inclinations from vertical, degrees (0 to 90): a map of vibration "
        "against inclination and rpm is what a planner reads before a build section.",
    )


class Distribution(SchemaModel):
    """uniform on [min, max]; normal or lognormal with the quantity's own mean and std."""

    kind: Literal["uniform", "normal", "lognormal"] = Field(
        description="uniform (min, max), normal or lognormal (mean, std) (text)."
    )
    min: Bound | None = Field(default=None, description="Lower end (uniform), input's unit.")
    max: Bound | None = Field(default=None, description="Upper end (uniform), input's unit.")
    mean: Bound | None = Field(default=None, description="Mean (normal, lognormal), input's unit.")
    std: Bound | None = Field(
        default=None, gt=0, description="Standard deviation (normal, lognormal), input's unit."
    )

    @model_validator(mode="after")
    def _parameters(self):
        if self.kind == "uniform":
            if self.min is None or self.max is None or not self.min < self.max:
                raise ValueError("uniform needs min < max")
        elif self.mean is None or self.std is None:
            raise ValueError(f"{self.kind} needs mean and std")
        elif self.kind == "lognormal" and self.mean <= 0:
            raise ValueError("lognormal needs mean > 0")
        return self


class Distributions(SchemaModel):
    """The uncertain inputs (SI units of the case fields of the same name)."""

    formation_axial_stiffness_n_m: Annotated[Distribution | None, InUnits] = Field(
        default=None, description="Formation axial stiffness at the bit, N/m."
    )
    formation_youngs_modulus_pa: Annotated[Distribution | None, InUnits] = Field(
        default=None, description="Formation Young's modulus (Hertz contact), Pa."
    )
    viscous_damping_n_s_m2: Annotated[Distribution | None, InUnits] = Field(
        default=None, description="Mud viscous damping per unit length, N s/m^2."
    )
    mud_density_kg_m3: Annotated[Distribution | None, InUnits] = Field(
        default=None, description="Mud density, kg/m^3."
    )


class Samples(SchemaModel):
    count: int = Field(ge=1, le=10_000, description="Monte Carlo samples (count).")
    seed: int = Field(default=0, ge=0, lt=2**63, description="Seed of the sample (>= 0).")
    distributions: Distributions = Field(description="Distribution of each uncertain input.")


class SweepOptions(SchemaModel):
    time_limit_s: float | None = Field(
        default=None,
        gt=0,
        description="Wall time the sweep may take, s: past it the points not yet finished "
        "are not run (status not_run) and the finished ones are the result; null: none (the "
        "service's own limit still holds).",
    )


class SweepRequest(SchemaModel):
    case: Case = Field(description="The case document every point starts from.")
    grid: Grid | None = Field(default=None, description="Inputs swept on a grid (product).")
    samples: Samples | None = Field(default=None, description="Monte Carlo sample.")
    units: Units = Field(default="si", description="The result's units: " + UNITS_DESCRIPTION)
    options: SweepOptions = Field(default_factory=SweepOptions, description="Run options.")

    @model_validator(mode="after")
    def _consistent(self):
        errors = []
        grid = {} if self.grid is None else self.grid.model_dump(exclude_none=True)
        drawn = (
            {} if self.samples is None else self.samples.distributions.model_dump(exclude_none=True)
        )
        if not grid and not drawn:
            errors.append(
                field_error(
                    "nothing_to_sweep",
                    "name at least one grid input or one sampled distribution",
                    ("grid",),
                    None,
                )
            )
        kinds = [c.kind for c in self.case.string]
        for name, kind in (
            ("vard_frequency_hz", "vard_tool"),
            ("vard_force_amplitude_n", "vard_tool"),
            ("shock_sub_stiffness_n_m", "shock_sub"),
        ):
            if name in grid and kind not in kinds:
                errors.append(
                    field_error(f"no_{kind}", f"the case has no {kind}", ("grid", name), None)
                )
        points = 1
        for values in grid.values():
            points *= len(values)
        points *= self.samples.count if self.samples is not None else 1
        if points > MAX_POINTS:
            errors.append(
                field_error(
                    "too_many_points",
                    f"{points} points; at most {MAX_POINTS} in one sweep",
                    ("grid",),
                    None,
                )
            )
        if errors:
            raise ValidationError.from_exception_data(type(self).__name__, errors)
        return self

"""Pydantic v2 schema of a drillstring case document (see /work/shared/MODEL.md): the
wellbore, the string (documents/components.py), the operation, the simulation and
resonance settings, and the case-level checks, each located at the offending field.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, ValidationError, ValidationInfo, field_validator, model_validator
from pydantic_core import InitErrorDetails, PydanticCustomError

from documents.base import SchemaModel, _fmt, field_error
from documents.components import Component, Stabilizer
from documents.quantities import Measure

MAX_HARMONIC = 50  # highest rotary harmonic order a resonance check takes
WINDOW_STATIONS = 32  # default window stations per span in an inclined hole (model.windows)
LATERAL_MODES = 16  # default lateral assumed modes per plane

__all__ = ["Case", "MAX_HARMONIC", "Operation", "Resonance", "Simulation", "Wellbore"]

# --------------------------------------------------------------------------- wellbore


class Wellbore(SchemaModel):
    """The hole, the mud and the formation around the string."""

    hole_diameter_m: Measure = Field(gt=0, description="Hole (wellbore) diameter, m.")
    mud_density_kg_m3: Measure = Field(ge=0, description="Drilling mud density, kg/m3.")
    added_mass_coefficient: float = Field(
        default=1.0,
        ge=0,
        description="Added-mass coefficient Ca of the displaced mud, dimensionless.",
    )
    viscous_damping_n_s_m2: Measure = Field(
        default=0.0,
        ge=0,
        description="Mud viscous damping per unit length of string, N s/m2.",
    )
    formation_youngs_modulus_pa: Measure = Field(
        gt=0, description="Formation Young's modulus (Hertzian wall contact), Pa."
    )
    formation_poisson_ratio: float = Field(
        ge=0, lt=0.5, description="Formation Poisson ratio, dimensionless."
    )
    formation_axial_stiffness_n_m: Measure = Field(
        ge=0,
        description="Axial spring between bit and formation, N/m; 0 means a free bit.",
    )
    hertz_stiffness_n_m1_5: Measure | None = Field(
        default=None,
        gt=0,
        description=(
            "Hertzian contact constant k_H in F = k_H delta^1.5, N/m^1.5; "
            "overrides the value computed from the elastic constants when given."
        ),
    )
    inclination_deg: Measure = Field(
        default=0.0,
        ge=0,
        le=90,
        description=(
            "Inclination of the straight hole section from vertical, degrees (0 vertical, "
            "90 horizontal): gravity w_b cos(alpha) along the string, w_b sin(alpha) toward "
            "the low side."
        ),
    )


# ------------------------------------------------------------- operation and settings


class Operation(SchemaModel):
    """Operating point at the bit and the rotary table."""

    weight_on_bit_n: Measure = Field(ge=0, description="Static weight on bit, N.")
    rotary_speed_rpm: Measure = Field(ge=0, description="Rotary speed of the string, rpm.")
    torque_on_bit_n_m: Measure = Field(
        default=0.0, description="Driving torque on bit (couples the lateral planes), N m."
    )


class Simulation(SchemaModel):
    """Transient simulation settings; every field has a default."""

    duration_s: Measure = Field(
        default=10.0, gt=0, le=3600, description="Simulated time, s (at most 3600)."
    )
    output_sample_rate_hz: Measure = Field(
        default=1000.0,
        gt=0,
        le=20000,
        description="Rate at which the response is sampled for output, Hz (at most 20000).",
    )
    steady_state_start_s: Measure | None = Field(
        default=None,
        ge=0,
        description=(
            "Start of the analysis window, s; before duration_s. Default (null): half the duration."
        ),
    )
    initial_lateral_displacement_m: Measure | None = Field(
        default=None,
        ge=0,
        description=(
            "Initial displacement of each span's first lateral mode (v plane), m. Default "
            "(null): 0.001 in a vertical well, 0 in an inclined hole (there the sag already "
            "couples the axial force into the lateral motion, and a seed's ring-down on the "
            "resting spans would dominate the analysis window)."
        ),
    )
    axial_modes: int = Field(
        default=8, ge=1, le=40, description="Number of axial assumed modes (count)."
    )
    lateral_modes: int = Field(
        default=LATERAL_MODES,
        ge=1,
        le=40,
        description=(
            "Number of lateral assumed modes per plane (count): eigenmodes, and in an inclined "
            "hole 3 correction modes over the contact window of each span that may rest on the "
            "wall, which take the place of eigenmodes down to half this number; an inclined "
            "hole adds its gravity sag mode."
        ),
    )
    contact_stations_per_span: int = Field(
        default=24, ge=3, le=200, description="Wall-contact check stations per span (count)."
    )
    contact_window_stations: int | None = Field(
        default=None,
        ge=0,
        le=200,
        description=(
            "Extra wall-contact stations of each span that may rest on the wall (its "
            "pinned-pinned sag under the lateral weight reaches its clearance), spread over "
            "the stretch where it rests in the static state (with one regular spacing either "
            "side); the regular stations in that window are off (count). Default (null): 0 in "
            f"a vertical well, {WINDOW_STATIONS} in an inclined hole, where a span lying on the "
            "wall over a metre needs stations about 0.1 m apart to be held as the wall holds it."
        ),
    )
    relative_tolerance: float = Field(
        default=1e-6, gt=0, lt=1e-2, description="Integrator relative tolerance, dimensionless."
    )
    absolute_tolerance: float = Field(
        default=1e-6,
        gt=0,
        description="Integrator absolute tolerance, in the units of the generalized coordinates.",
    )
    max_steps_per_sample: int = Field(
        default=200_000,
        ge=10,
        le=10_000_000,
        description="IDAS steps allowed between two output samples, else it fails (count).",
    )

    @field_validator("steady_state_start_s")
    @classmethod
    def _start_before_end(cls, start: float | None, info: ValidationInfo) -> float | None:
        duration = info.data.get("duration_s")
        if start is not None and duration is not None and start >= duration:
            raise PydanticCustomError(
                "window_start_after_end",
                f"must be before duration_s ({_fmt(start)} s >= {_fmt(duration)} s)",
            )
        return start

    @property
    def analysis_start_s(self) -> float:
        """Start of the analysis window, s: steady_state_start_s or half the duration."""
        if self.steady_state_start_s is None:
            return self.duration_s / 2
        return self.steady_state_start_s


class Resonance(SchemaModel):
    """Resonance-avoidance settings; every field has a default."""

    margin: float = Field(
        default=0.10,
        gt=0,
        lt=1,
        description="Required separation relative to the natural frequency, dimensionless.",
    )
    modes: int = Field(
        default=4,
        ge=1,
        le=20,
        description="Number of axial and of lateral natural frequencies checked (count).",
    )
    rotary_harmonics: list[Annotated[int, Field(ge=1, le=MAX_HARMONIC)]] = Field(
        default_factory=lambda: [1, 2, 3],
        min_length=1,
        max_length=MAX_HARMONIC,
        description="Harmonic orders k of the rotary speed (1 to 50), excitation k * rpm / 60 Hz.",
    )


# ------------------------------------------------------------------------------- case


class Case(SchemaModel):
    """A drillstring case: wellbore, string from the bit upward, operation and settings."""

    schema_version: Literal[1] = Field(default=1, description="Case document version (1).")
    name: str = Field(min_length=1, description="Short case name (text).")
    description: str = Field(default="", description="Free description of the case (text).")
    wellbore: Wellbore = Field(description="Hole, mud and formation.")
    string: list[Component] = Field(
        min_length=1,
        description="Components from the bit upward; each has its own lengths in m.",
    )
    operation: Operation = Field(description="Operating point: WOB in N, speed in rpm.")
    simulation: Simulation = Field(
        default_factory=Simulation, description="Transient simulation settings (s, Hz)."
    )
    resonance: Resonance = Field(
        default_factory=Resonance, description="Resonance-avoidance settings (relative margin)."
    )

    @property
    def initial_lateral_displacement_m(self) -> float:
        """The seed of the parametric instabilities, m: `simulation`'s, or by default 1 mm
        in a vertical well and none in an inclined hole.

        In an inclined hole the static sag is a lateral displacement about which the axial
        force (the VARD force's included) acts, so lateral motion needs no seed; a resting
        span is held on the wall (penetration under 0.1 mm), and a 1 mm seed lifts it off
        and drops it: impacts that ring down at the mud's rate (time constant 5 s) over the
        whole analysis window and that neither this model nor the FE model converges
        (docs/directional.md)."""
        seed = self.simulation.initial_lateral_displacement_m
        if seed is not None:
            return seed
        return 0.001 if self.wellbore.inclination_deg == 0 else 0.0

    @property
    def contact_window_stations(self) -> int:
        """Window stations per span (`simulation`'s, or by default none in a vertical well
        and WINDOW_STATIONS in an inclined hole; model.windows)."""
        count = self.simulation.contact_window_stations
        if count is not None:
            return count
        return 0 if self.wellbore.inclination_deg == 0 else WINDOW_STATIONS

    @model_validator(mode="after")
    def _check_string(self) -> Case:
        errors = self._string_errors()
        if errors:
            raise ValidationError.from_exception_data(type(self).__name__, errors)
        return self

    def _string_errors(self) -> list[InitErrorDetails]:
        """Case-level checks, each located at the offending field of the string."""
        errors: list[InitErrorDetails] = []
        hole = self.wellbore.hole_diameter_m
        mud = self.wellbore.mud_density_kg_m3

        def at(i: int, field: str) -> tuple[str | int, ...]:
            # Same loc shape as pydantic's own errors inside the discriminated union.
            return ("string", i, self.string[i].kind, field)

        first = self.string[0]
        if first.kind != "bit":
            errors.append(
                field_error(
                    "bit_not_first",
                    f"the first component must be the bit (found {first.kind!r})",
                    at(0, "kind"),
                    first.kind,
                )
            )
        seen: dict[str, int] = {}
        for i, comp in enumerate(self.string):
            if comp.kind == "bit" and i > 0:
                errors.append(
                    field_error(
                        "extra_bit",
                        "only one bit is allowed, and it must be the first component",
                        at(i, "kind"),
                        comp.kind,
                    )
                )
            if comp.kind in ("shock_sub", "vard_tool"):
                if comp.kind in seen:
                    errors.append(
                        field_error(
                            "duplicate_component",
                            f"at most one {comp.kind} is allowed "
                            f"(the first is string[{seen[comp.kind]}])",
                            at(i, "kind"),
                            comp.kind,
                        )
                    )
                else:
                    seen[comp.kind] = i
            if comp.outer_diameter_m > hole:
                errors.append(
                    field_error(
                        "wider_than_hole",
                        f"wider than the hole ({_fmt(comp.outer_diameter_m)} m > {_fmt(hole)} m)",
                        at(i, "outer_diameter_m"),
                        comp.outer_diameter_m,
                    )
                )
            if isinstance(comp, Stabilizer) and comp.blade_diameter_m > hole:
                errors.append(
                    field_error(
                        "wider_than_hole",
                        f"wider than the hole ({_fmt(comp.blade_diameter_m)} m > {_fmt(hole)} m)",
                        at(i, "blade_diameter_m"),
                        comp.blade_diameter_m,
                    )
                )
            if comp.density_kg_m3 <= mud:
                errors.append(
                    field_error(
                        "not_heavier_than_mud",
                        f"must be greater than the mud density ({_fmt(comp.density_kg_m3)} "
                        f"kg/m3 <= {_fmt(mud)} kg/m3), otherwise the buoyed weight is not positive",
                        at(i, "density_kg_m3"),
                        comp.density_kg_m3,
                    )
                )
        if not any(comp.kind == "stabilizer" for comp in self.string):
            errors.append(
                field_error(
                    "no_stabilizer",
                    "needs at least one stabilizer (the lateral model spans the BHA "
                    "from the bit to the top stabilizer)",
                    ("string",),
                    None,
                )
            )
        return errors

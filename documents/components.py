"""The string components of a case (see /work/shared/MODEL.md), from the bit upward:
one model per kind, told apart by `kind`."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, ValidationInfo, field_validator
from pydantic_core import PydanticCustomError

from documents.base import SchemaModel, _fmt
from documents.quantities import Measure

__all__ = [
    "Bit",
    "Collar",
    "Component",
    "COMPONENT_KINDS",
    "DrillPipe",
    "Hwdp",
    "ShockSub",
    "Stabilizer",
    "VardTool",
]

STEEL_YOUNGS_MODULUS_PA = 2.1e11
STEEL_DENSITY_KG_M3 = 7850.0

#: Component kinds in the order MODEL.md lists them.
COMPONENT_KINDS: tuple[str, ...] = (
    "bit",
    "vard_tool",
    "shock_sub",
    "stabilizer",
    "collar",
    "hwdp",
    "drill_pipe",
)


def _against_body(diameter: float, info: ValidationInfo, error: str, inside: bool) -> float:
    """``diameter`` (m) held against the outer_diameter_m validated before it: smaller
    (``inside``: a bore) or at least as large (blades); ``error`` is the error's type."""
    outer = info.data.get("outer_diameter_m")
    if outer is not None and (diameter >= outer if inside else diameter < outer):
        relation, shown = ("smaller than", ">=") if inside else ("at least", "<")
        raise PydanticCustomError(
            error,
            f"must be {relation} outer_diameter_m ({_fmt(diameter)} m {shown} {_fmt(outer)} m)",
        )
    return diameter


class _ComponentBase(SchemaModel):
    """Fields common to every string component."""

    kind: str = Field(description="Component kind, the discriminator.")
    length_m: Measure = Field(gt=0, description="Length along the string, m.")
    outer_diameter_m: Measure = Field(gt=0, description="Outer (body) diameter, m.")
    inner_diameter_m: Measure = Field(
        ge=0, description="Inner (bore) diameter, m; smaller than outer_diameter_m."
    )
    youngs_modulus_pa: Measure = Field(
        default=STEEL_YOUNGS_MODULUS_PA, gt=0, description="Young's modulus, Pa."
    )
    density_kg_m3: Measure = Field(
        default=STEEL_DENSITY_KG_M3, gt=0, description="Material density, kg/m3."
    )
    mass_eccentricity_m: Measure = Field(
        default=0.0,
        ge=0,
        description="Offset of the mass centre from the axis (bent or worn tubular), m.",
    )

    @field_validator("inner_diameter_m")
    @classmethod
    def _bore_inside_body(cls, inner: float, info: ValidationInfo) -> float:
        return _against_body(inner, info, "inner_diameter_too_large", inside=True)


class Bit(_ComponentBase):
    """The drill bit; always the first component (s = 0 is its face)."""

    kind: Literal["bit"] = Field(default="bit", description="Component kind: the drill bit.")


class Collar(_ComponentBase):
    """A drill collar."""

    kind: Literal["collar"] = Field(default="collar", description="Component kind: drill collar.")


class Hwdp(_ComponentBase):
    """Heavy-weight drill pipe."""

    kind: Literal["hwdp"] = Field(
        default="hwdp", description="Component kind: heavy-weight drill pipe."
    )


class DrillPipe(_ComponentBase):
    """Drill pipe."""

    kind: Literal["drill_pipe"] = Field(
        default="drill_pipe", description="Component kind: drill pipe."
    )


class Stabilizer(_ComponentBase):
    """A stabilizer; a lateral pinned support at its centre."""

    kind: Literal["stabilizer"] = Field(
        default="stabilizer", description="Component kind: stabilizer (lateral support)."
    )
    blade_diameter_m: Measure = Field(
        gt=0,
        description="Blade (gauge) diameter, m; between outer_diameter_m and the hole diameter.",
    )

    @field_validator("blade_diameter_m")
    @classmethod
    def _blades_outside_body(cls, blade: float, info: ValidationInfo) -> float:
        return _against_body(blade, info, "blade_smaller_than_body", inside=False)


class VardTool(_ComponentBase):
    """Vibration-assisted rotary drilling tool: axial force F_V sin(2 pi f_V t) at its centre."""

    kind: Literal["vard_tool"] = Field(
        default="vard_tool", description="Component kind: VARD axial force generator."
    )
    force_amplitude_n: Measure = Field(ge=0, description="Amplitude F_V of the axial force, N.")
    frequency_hz: Measure = Field(gt=0, description="Frequency f_V of the axial force, Hz.")


class ShockSub(_ComponentBase):
    """Shock sub: a series axial spring and dashpot at its centre."""

    kind: Literal["shock_sub"] = Field(
        default="shock_sub", description="Component kind: shock sub (series axial spring)."
    )
    axial_stiffness_n_m: Measure = Field(gt=0, description="Series axial spring stiffness, N/m.")
    axial_damping_n_s_m: Measure = Field(
        default=0.0, ge=0, description="Series axial dashpot coefficient, N s/m."
    )


Component = Annotated[
    Bit | VardTool | ShockSub | Stabilizer | Collar | Hwdp | DrillPipe,
    Field(discriminator="kind"),
]

_KIND_MODELS: dict[str, type[_ComponentBase]] = {
    "bit": Bit,
    "vard_tool": VardTool,
    "shock_sub": ShockSub,
    "stabilizer": Stabilizer,
    "collar": Collar,
    "hwdp": Hwdp,
    "drill_pipe": DrillPipe,
}

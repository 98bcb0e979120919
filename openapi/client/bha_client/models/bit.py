from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Bit")


@_attrs_define
class Bit:
    """The drill bit; always the first component (s = 0 is its face).

    Attributes:
        inner_diameter_m (float): Inner (bore) diameter, m; smaller than outer_diameter_m.
        length_m (float): Length along the string, m.
        outer_diameter_m (float): Outer (body) diameter, m.
        density_kg_m3 (float | Unset): Material density, kg/m3. Default: 7850.0.
        kind (Literal['bit'] | Unset): Component kind: the drill bit. Default: 'bit'.
        mass_eccentricity_m (float | Unset): Offset of the mass centre from the axis (bent or worn tubular), m. Default:
            0.0.
        youngs_modulus_pa (float | Unset): Young's modulus, Pa. Default: 210000000000.0.
    """

    inner_diameter_m: float
    length_m: float
    outer_diameter_m: float
    density_kg_m3: float | Unset = 7850.0
    kind: Literal["bit"] | Unset = "bit"
    mass_eccentricity_m: float | Unset = 0.0
    youngs_modulus_pa: float | Unset = 210000000000.0

    def to_dict(self) -> dict[str, Any]:
        inner_diameter_m = self.inner_diameter_m

        length_m = self.length_m

        outer_diameter_m = self.outer_diameter_m

        density_kg_m3 = self.density_kg_m3

        kind = self.kind

        mass_eccentricity_m = self.mass_eccentricity_m

        youngs_modulus_pa = self.youngs_modulus_pa

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "inner_diameter_m": inner_diameter_m,
                "length_m": length_m,
                "outer_diameter_m": outer_diameter_m,
            }
        )
        if density_kg_m3 is not UNSET:
            field_dict["density_kg_m3"] = density_kg_m3
        if kind is not UNSET:
            field_dict["kind"] = kind
        if mass_eccentricity_m is not UNSET:
            field_dict["mass_eccentricity_m"] = mass_eccentricity_m
        if youngs_modulus_pa is not UNSET:
            field_dict["youngs_modulus_pa"] = youngs_modulus_pa

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        inner_diameter_m = d.pop("inner_diameter_m")

        length_m = d.pop("length_m")

        outer_diameter_m = d.pop("outer_diameter_m")

        density_kg_m3 = d.pop("density_kg_m3", UNSET)

        kind = cast(Literal["bit"] | Unset, d.pop("kind", UNSET))
        if kind != "bit" and not isinstance(kind, Unset):
            raise ValueError(f"kind must match const 'bit', got '{kind}'")

        mass_eccentricity_m = d.pop("mass_eccentricity_m", UNSET)

        youngs_modulus_pa = d.pop("youngs_modulus_pa", UNSET)

        bit = cls(
            inner_diameter_m=inner_diameter_m,
            length_m=length_m,
            outer_diameter_m=outer_diameter_m,
            density_kg_m3=density_kg_m3,
            kind=kind,
            mass_eccentricity_m=mass_eccentricity_m,
            youngs_modulus_pa=youngs_modulus_pa,
        )

        return bit

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Wellbore")


@_attrs_define
class Wellbore:
    """The hole, the mud and the formation around the string.

    Attributes:
        formation_axial_stiffness_n_m (float): Axial spring between bit and formation, N/m; 0 means a free bit.
        formation_poisson_ratio (float): Formation Poisson ratio, dimensionless.
        formation_youngs_modulus_pa (float): Formation Young's modulus (Hertzian wall contact), Pa.
        hole_diameter_m (float): Hole (wellbore) diameter, m.
        mud_density_kg_m3 (float): Drilling mud density, kg/m3.
        added_mass_coefficient (float | Unset): Added-mass coefficient Ca of the displaced mud, dimensionless. Default:
            1.0.
        hertz_stiffness_n_m1_5 (float | None | Unset): Hertzian contact constant k_H in F = k_H delta^1.5, N/m^1.5;
            overrides the value computed from the elastic constants when given.
        inclination_deg (float | Unset): Inclination of the straight hole section from vertical, degrees (0 vertical, 90
            horizontal): gravity w_b cos(alpha) along the string, w_b sin(alpha) toward the low side. Default: 0.0.
        viscous_damping_n_s_m2 (float | Unset): Mud viscous damping per unit length of string, N s/m2. Default: 0.0.
    """

    formation_axial_stiffness_n_m: float
    formation_poisson_ratio: float
    formation_youngs_modulus_pa: float
    hole_diameter_m: float
    mud_density_kg_m3: float
    added_mass_coefficient: float | Unset = 1.0
    hertz_stiffness_n_m1_5: float | None | Unset = UNSET
    inclination_deg: float | Unset = 0.0
    viscous_damping_n_s_m2: float | Unset = 0.0

    def to_dict(self) -> dict[str, Any]:
        formation_axial_stiffness_n_m = self.formation_axial_stiffness_n_m

        formation_poisson_ratio = self.formation_poisson_ratio

        formation_youngs_modulus_pa = self.formation_youngs_modulus_pa

        hole_diameter_m = self.hole_diameter_m

        mud_density_kg_m3 = self.mud_density_kg_m3

        added_mass_coefficient = self.added_mass_coefficient

        hertz_stiffness_n_m1_5: float | None | Unset
        if isinstance(self.hertz_stiffness_n_m1_5, Unset):
            hertz_stiffness_n_m1_5 = UNSET
        else:
            hertz_stiffness_n_m1_5 = self.hertz_stiffness_n_m1_5

        inclination_deg = self.inclination_deg

        viscous_damping_n_s_m2 = self.viscous_damping_n_s_m2

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "formation_axial_stiffness_n_m": formation_axial_stiffness_n_m,
                "formation_poisson_ratio": formation_poisson_ratio,
                "formation_youngs_modulus_pa": formation_youngs_modulus_pa,
                "hole_diameter_m": hole_diameter_m,
                "mud_density_kg_m3": mud_density_kg_m3,
            }
        )
        if added_mass_coefficient is not UNSET:
            field_dict["added_mass_coefficient"] = added_mass_coefficient
        if hertz_stiffness_n_m1_5 is not UNSET:
            field_dict["hertz_stiffness_n_m1_5"] = hertz_stiffness_n_m1_5
        if inclination_deg is not UNSET:
            field_dict["inclination_deg"] = inclination_deg
        if viscous_damping_n_s_m2 is not UNSET:
            field_dict["viscous_damping_n_s_m2"] = viscous_damping_n_s_m2

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        formation_axial_stiffness_n_m = d.pop("formation_axial_stiffness_n_m")

        formation_poisson_ratio = d.pop("formation_poisson_ratio")

        formation_youngs_modulus_pa = d.pop("formation_youngs_modulus_pa")

        hole_diameter_m = d.pop("hole_diameter_m")

        mud_density_kg_m3 = d.pop("mud_density_kg_m3")

        added_mass_coefficient = d.pop("added_mass_coefficient", UNSET)

        def _parse_hertz_stiffness_n_m1_5(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        hertz_stiffness_n_m1_5 = _parse_hertz_stiffness_n_m1_5(d.pop("hertz_stiffness_n_m1_5", UNSET))

        inclination_deg = d.pop("inclination_deg", UNSET)

        viscous_damping_n_s_m2 = d.pop("viscous_damping_n_s_m2", UNSET)

        wellbore = cls(
            formation_axial_stiffness_n_m=formation_axial_stiffness_n_m,
            formation_poisson_ratio=formation_poisson_ratio,
            formation_youngs_modulus_pa=formation_youngs_modulus_pa,
            hole_diameter_m=hole_diameter_m,
            mud_density_kg_m3=mud_density_kg_m3,
            added_mass_coefficient=added_mass_coefficient,
            hertz_stiffness_n_m1_5=hertz_stiffness_n_m1_5,
            inclination_deg=inclination_deg,
            viscous_damping_n_s_m2=viscous_damping_n_s_m2,
        )

        return wellbore

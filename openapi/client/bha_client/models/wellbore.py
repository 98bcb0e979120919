from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.quantity import Quantity


T = TypeVar("T", bound="Wellbore")


@_attrs_define
class Wellbore:
    """The hole, the mud and the formation around the string.

    Attributes:
        formation_axial_stiffness_n_m (float | Quantity | str): Axial spring between bit and formation, N/m; 0 means a
            free bit.
        formation_poisson_ratio (float): Formation Poisson ratio, dimensionless.
        formation_youngs_modulus_pa (float | Quantity | str): Formation Young's modulus (Hertzian wall contact), Pa.
        hole_diameter_m (float | Quantity | str): Hole (wellbore) diameter, m.
        mud_density_kg_m3 (float | Quantity | str): Drilling mud density, kg/m3.
        added_mass_coefficient (float | Unset): Added-mass coefficient Ca of the displaced mud, dimensionless. Default:
            1.0.
        hertz_stiffness_n_m1_5 (float | None | Quantity | str | Unset): Hertzian contact constant k_H in F = k_H
            delta^1.5, N/m^1.5; overrides the value computed from the elastic constants when given.
        inclination_deg (float | Quantity | str | Unset): Inclination of the straight hole section from vertical,
            degrees (0 vertical, 90 horizontal): gravity w_b cos(alpha) along the string, w_b sin(alpha) toward the low
            side. Default: 0.0.
        viscous_damping_n_s_m2 (float | Quantity | str | Unset): Mud viscous damping per unit length of string, N s/m2.
            Default: 0.0.
    """

    formation_axial_stiffness_n_m: float | Quantity | str
    formation_poisson_ratio: float
    formation_youngs_modulus_pa: float | Quantity | str
    hole_diameter_m: float | Quantity | str
    mud_density_kg_m3: float | Quantity | str
    added_mass_coefficient: float | Unset = 1.0
    hertz_stiffness_n_m1_5: float | None | Quantity | str | Unset = UNSET
    inclination_deg: float | Quantity | str | Unset = 0.0
    viscous_damping_n_s_m2: float | Quantity | str | Unset = 0.0

    def to_dict(self) -> dict[str, Any]:
        from ..models.quantity import Quantity  # noqa: PLC0415

        formation_axial_stiffness_n_m: dict[str, Any] | float | str
        if isinstance(self.formation_axial_stiffness_n_m, Quantity):
            formation_axial_stiffness_n_m = self.formation_axial_stiffness_n_m.to_dict()
        else:
            formation_axial_stiffness_n_m = self.formation_axial_stiffness_n_m

        formation_poisson_ratio = self.formation_poisson_ratio

        formation_youngs_modulus_pa: dict[str, Any] | float | str
        if isinstance(self.formation_youngs_modulus_pa, Quantity):
            formation_youngs_modulus_pa = self.formation_youngs_modulus_pa.to_dict()
        else:
            formation_youngs_modulus_pa = self.formation_youngs_modulus_pa

        hole_diameter_m: dict[str, Any] | float | str
        if isinstance(self.hole_diameter_m, Quantity):
            hole_diameter_m = self.hole_diameter_m.to_dict()
        else:
            hole_diameter_m = self.hole_diameter_m

        mud_density_kg_m3: dict[str, Any] | float | str
        if isinstance(self.mud_density_kg_m3, Quantity):
            mud_density_kg_m3 = self.mud_density_kg_m3.to_dict()
        else:
            mud_density_kg_m3 = self.mud_density_kg_m3

        added_mass_coefficient = self.added_mass_coefficient

        hertz_stiffness_n_m1_5: dict[str, Any] | float | None | str | Unset
        if isinstance(self.hertz_stiffness_n_m1_5, Unset):
            hertz_stiffness_n_m1_5 = UNSET
        elif isinstance(self.hertz_stiffness_n_m1_5, Quantity):
            hertz_stiffness_n_m1_5 = self.hertz_stiffness_n_m1_5.to_dict()
        else:
            hertz_stiffness_n_m1_5 = self.hertz_stiffness_n_m1_5

        inclination_deg: dict[str, Any] | float | str | Unset
        if isinstance(self.inclination_deg, Unset):
            inclination_deg = UNSET
        elif isinstance(self.inclination_deg, Quantity):
            inclination_deg = self.inclination_deg.to_dict()
        else:
            inclination_deg = self.inclination_deg

        viscous_damping_n_s_m2: dict[str, Any] | float | str | Unset
        if isinstance(self.viscous_damping_n_s_m2, Unset):
            viscous_damping_n_s_m2 = UNSET
        elif isinstance(self.viscous_damping_n_s_m2, Quantity):
            viscous_damping_n_s_m2 = self.viscous_damping_n_s_m2.to_dict()
        else:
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
        from ..models.quantity import Quantity  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_formation_axial_stiffness_n_m(data: object) -> float | Quantity | str:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                formation_axial_stiffness_n_m_type_1 = Quantity.from_dict(data)

                return formation_axial_stiffness_n_m_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | Quantity | str, data)

        formation_axial_stiffness_n_m = _parse_formation_axial_stiffness_n_m(d.pop("formation_axial_stiffness_n_m"))

        formation_poisson_ratio = d.pop("formation_poisson_ratio")

        def _parse_formation_youngs_modulus_pa(data: object) -> float | Quantity | str:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                formation_youngs_modulus_pa_type_1 = Quantity.from_dict(data)

                return formation_youngs_modulus_pa_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | Quantity | str, data)

        formation_youngs_modulus_pa = _parse_formation_youngs_modulus_pa(d.pop("formation_youngs_modulus_pa"))

        def _parse_hole_diameter_m(data: object) -> float | Quantity | str:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                hole_diameter_m_type_1 = Quantity.from_dict(data)

                return hole_diameter_m_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | Quantity | str, data)

        hole_diameter_m = _parse_hole_diameter_m(d.pop("hole_diameter_m"))

        def _parse_mud_density_kg_m3(data: object) -> float | Quantity | str:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                mud_density_kg_m3_type_1 = Quantity.from_dict(data)

                return mud_density_kg_m3_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | Quantity | str, data)

        mud_density_kg_m3 = _parse_mud_density_kg_m3(d.pop("mud_density_kg_m3"))

        added_mass_coefficient = d.pop("added_mass_coefficient", UNSET)

        def _parse_hertz_stiffness_n_m1_5(data: object) -> float | None | Quantity | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                hertz_stiffness_n_m1_5_type_1 = Quantity.from_dict(data)

                return hertz_stiffness_n_m1_5_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | None | Quantity | str | Unset, data)

        hertz_stiffness_n_m1_5 = _parse_hertz_stiffness_n_m1_5(d.pop("hertz_stiffness_n_m1_5", UNSET))

        def _parse_inclination_deg(data: object) -> float | Quantity | str | Unset:
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                inclination_deg_type_1 = Quantity.from_dict(data)

                return inclination_deg_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | Quantity | str | Unset, data)

        inclination_deg = _parse_inclination_deg(d.pop("inclination_deg", UNSET))

        def _parse_viscous_damping_n_s_m2(data: object) -> float | Quantity | str | Unset:
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                viscous_damping_n_s_m2_type_1 = Quantity.from_dict(data)

                return viscous_damping_n_s_m2_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | Quantity | str | Unset, data)

        viscous_damping_n_s_m2 = _parse_viscous_damping_n_s_m2(d.pop("viscous_damping_n_s_m2", UNSET))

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

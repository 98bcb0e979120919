from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.distribution import Distribution


T = TypeVar("T", bound="Distributions")


@_attrs_define
class Distributions:
    """The uncertain inputs (SI units of the case fields of the same name).

    Attributes:
        formation_axial_stiffness_n_m (Distribution | None | Unset): Formation axial stiffness at the bit, N/m.
        formation_youngs_modulus_pa (Distribution | None | Unset): Formation Young's modulus (Hertz contact), Pa.
        mud_density_kg_m3 (Distribution | None | Unset): Mud density, kg/m^3.
        viscous_damping_n_s_m2 (Distribution | None | Unset): Mud viscous damping per unit length, N s/m^2.
    """

    formation_axial_stiffness_n_m: Distribution | None | Unset = UNSET
    formation_youngs_modulus_pa: Distribution | None | Unset = UNSET
    mud_density_kg_m3: Distribution | None | Unset = UNSET
    viscous_damping_n_s_m2: Distribution | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.distribution import Distribution  # noqa: PLC0415

        formation_axial_stiffness_n_m: dict[str, Any] | None | Unset
        if isinstance(self.formation_axial_stiffness_n_m, Unset):
            formation_axial_stiffness_n_m = UNSET
        elif isinstance(self.formation_axial_stiffness_n_m, Distribution):
            formation_axial_stiffness_n_m = self.formation_axial_stiffness_n_m.to_dict()
        else:
            formation_axial_stiffness_n_m = self.formation_axial_stiffness_n_m

        formation_youngs_modulus_pa: dict[str, Any] | None | Unset
        if isinstance(self.formation_youngs_modulus_pa, Unset):
            formation_youngs_modulus_pa = UNSET
        elif isinstance(self.formation_youngs_modulus_pa, Distribution):
            formation_youngs_modulus_pa = self.formation_youngs_modulus_pa.to_dict()
        else:
            formation_youngs_modulus_pa = self.formation_youngs_modulus_pa

        mud_density_kg_m3: dict[str, Any] | None | Unset
        if isinstance(self.mud_density_kg_m3, Unset):
            mud_density_kg_m3 = UNSET
        elif isinstance(self.mud_density_kg_m3, Distribution):
            mud_density_kg_m3 = self.mud_density_kg_m3.to_dict()
        else:
            mud_density_kg_m3 = self.mud_density_kg_m3

        viscous_damping_n_s_m2: dict[str, Any] | None | Unset
        if isinstance(self.viscous_damping_n_s_m2, Unset):
            viscous_damping_n_s_m2 = UNSET
        elif isinstance(self.viscous_damping_n_s_m2, Distribution):
            viscous_damping_n_s_m2 = self.viscous_damping_n_s_m2.to_dict()
        else:
            viscous_damping_n_s_m2 = self.viscous_damping_n_s_m2

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if formation_axial_stiffness_n_m is not UNSET:
            field_dict["formation_axial_stiffness_n_m"] = formation_axial_stiffness_n_m
        if formation_youngs_modulus_pa is not UNSET:
            field_dict["formation_youngs_modulus_pa"] = formation_youngs_modulus_pa
        if mud_density_kg_m3 is not UNSET:
            field_dict["mud_density_kg_m3"] = mud_density_kg_m3
        if viscous_damping_n_s_m2 is not UNSET:
            field_dict["viscous_damping_n_s_m2"] = viscous_damping_n_s_m2

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.distribution import Distribution  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_formation_axial_stiffness_n_m(data: object) -> Distribution | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                formation_axial_stiffness_n_m_type_0 = Distribution.from_dict(data)

                return formation_axial_stiffness_n_m_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Distribution | None | Unset, data)

        formation_axial_stiffness_n_m = _parse_formation_axial_stiffness_n_m(
            d.pop("formation_axial_stiffness_n_m", UNSET)
        )

        def _parse_formation_youngs_modulus_pa(data: object) -> Distribution | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                formation_youngs_modulus_pa_type_0 = Distribution.from_dict(data)

                return formation_youngs_modulus_pa_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Distribution | None | Unset, data)

        formation_youngs_modulus_pa = _parse_formation_youngs_modulus_pa(d.pop("formation_youngs_modulus_pa", UNSET))

        def _parse_mud_density_kg_m3(data: object) -> Distribution | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                mud_density_kg_m3_type_0 = Distribution.from_dict(data)

                return mud_density_kg_m3_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Distribution | None | Unset, data)

        mud_density_kg_m3 = _parse_mud_density_kg_m3(d.pop("mud_density_kg_m3", UNSET))

        def _parse_viscous_damping_n_s_m2(data: object) -> Distribution | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                viscous_damping_n_s_m2_type_0 = Distribution.from_dict(data)

                return viscous_damping_n_s_m2_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Distribution | None | Unset, data)

        viscous_damping_n_s_m2 = _parse_viscous_damping_n_s_m2(d.pop("viscous_damping_n_s_m2", UNSET))

        distributions = cls(
            formation_axial_stiffness_n_m=formation_axial_stiffness_n_m,
            formation_youngs_modulus_pa=formation_youngs_modulus_pa,
            mud_density_kg_m3=mud_density_kg_m3,
            viscous_damping_n_s_m2=viscous_damping_n_s_m2,
        )

        return distributions

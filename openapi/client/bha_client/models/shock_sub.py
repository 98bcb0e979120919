from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.quantity import Quantity


T = TypeVar("T", bound="ShockSub")


@_attrs_define
class ShockSub:
    """Shock sub: a series axial spring and dashpot at its centre.

    Attributes:
        axial_stiffness_n_m (float | Quantity | str): Series axial spring stiffness, N/m.
        inner_diameter_m (float | Quantity | str): Inner (bore) diameter, m; smaller than outer_diameter_m.
        length_m (float | Quantity | str): Length along the string, m.
        outer_diameter_m (float | Quantity | str): Outer (body) diameter, m.
        axial_damping_n_s_m (float | Quantity | str | Unset): Series axial dashpot coefficient, N s/m. Default: 0.0.
        density_kg_m3 (float | Quantity | str | Unset): Material density, kg/m3. Default: 7850.0.
        kind (Literal['shock_sub'] | Unset): Component kind: shock sub (series axial spring). Default: 'shock_sub'.
        mass_eccentricity_m (float | Quantity | str | Unset): Offset of the mass centre from the axis (bent or worn
            tubular), m. Default: 0.0.
        youngs_modulus_pa (float | Quantity | str | Unset): Young's modulus, Pa. Default: 210000000000.0.
    """

    axial_stiffness_n_m: float | Quantity | str
    inner_diameter_m: float | Quantity | str
    length_m: float | Quantity | str
    outer_diameter_m: float | Quantity | str
    axial_damping_n_s_m: float | Quantity | str | Unset = 0.0
    density_kg_m3: float | Quantity | str | Unset = 7850.0
    kind: Literal["shock_sub"] | Unset = "shock_sub"
    mass_eccentricity_m: float | Quantity | str | Unset = 0.0
    youngs_modulus_pa: float | Quantity | str | Unset = 210000000000.0

    def to_dict(self) -> dict[str, Any]:
        from ..models.quantity import Quantity  # noqa: PLC0415

        axial_stiffness_n_m: dict[str, Any] | float | str
        if isinstance(self.axial_stiffness_n_m, Quantity):
            axial_stiffness_n_m = self.axial_stiffness_n_m.to_dict()
        else:
            axial_stiffness_n_m = self.axial_stiffness_n_m

        inner_diameter_m: dict[str, Any] | float | str
        if isinstance(self.inner_diameter_m, Quantity):
            inner_diameter_m = self.inner_diameter_m.to_dict()
        else:
            inner_diameter_m = self.inner_diameter_m

        length_m: dict[str, Any] | float | str
        if isinstance(self.length_m, Quantity):
            length_m = self.length_m.to_dict()
        else:
            length_m = self.length_m

        outer_diameter_m: dict[str, Any] | float | str
        if isinstance(self.outer_diameter_m, Quantity):
            outer_diameter_m = self.outer_diameter_m.to_dict()
        else:
            outer_diameter_m = self.outer_diameter_m

        axial_damping_n_s_m: dict[str, Any] | float | str | Unset
        if isinstance(self.axial_damping_n_s_m, Unset):
            axial_damping_n_s_m = UNSET
        elif isinstance(self.axial_damping_n_s_m, Quantity):
            axial_damping_n_s_m = self.axial_damping_n_s_m.to_dict()
        else:
            axial_damping_n_s_m = self.axial_damping_n_s_m

        density_kg_m3: dict[str, Any] | float | str | Unset
        if isinstance(self.density_kg_m3, Unset):
            density_kg_m3 = UNSET
        elif isinstance(self.density_kg_m3, Quantity):
            density_kg_m3 = self.density_kg_m3.to_dict()
        else:
            density_kg_m3 = self.density_kg_m3

        kind = self.kind

        mass_eccentricity_m: dict[str, Any] | float | str | Unset
        if isinstance(self.mass_eccentricity_m, Unset):
            mass_eccentricity_m = UNSET
        elif isinstance(self.mass_eccentricity_m, Quantity):
            mass_eccentricity_m = self.mass_eccentricity_m.to_dict()
        else:
            mass_eccentricity_m = self.mass_eccentricity_m

        youngs_modulus_pa: dict[str, Any] | float | str | Unset
        if isinstance(self.youngs_modulus_pa, Unset):
            youngs_modulus_pa = UNSET
        elif isinstance(self.youngs_modulus_pa, Quantity):
            youngs_modulus_pa = self.youngs_modulus_pa.to_dict()
        else:
            youngs_modulus_pa = self.youngs_modulus_pa

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "axial_stiffness_n_m": axial_stiffness_n_m,
                "inner_diameter_m": inner_diameter_m,
                "length_m": length_m,
                "outer_diameter_m": outer_diameter_m,
            }
        )
        if axial_damping_n_s_m is not UNSET:
            field_dict["axial_damping_n_s_m"] = axial_damping_n_s_m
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
        from ..models.quantity import Quantity  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_axial_stiffness_n_m(data: object) -> float | Quantity | str:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                axial_stiffness_n_m_type_1 = Quantity.from_dict(data)

                return axial_stiffness_n_m_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | Quantity | str, data)

        axial_stiffness_n_m = _parse_axial_stiffness_n_m(d.pop("axial_stiffness_n_m"))

        def _parse_inner_diameter_m(data: object) -> float | Quantity | str:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                inner_diameter_m_type_1 = Quantity.from_dict(data)

                return inner_diameter_m_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | Quantity | str, data)

        inner_diameter_m = _parse_inner_diameter_m(d.pop("inner_diameter_m"))

        def _parse_length_m(data: object) -> float | Quantity | str:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                length_m_type_1 = Quantity.from_dict(data)

                return length_m_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | Quantity | str, data)

        length_m = _parse_length_m(d.pop("length_m"))

        def _parse_outer_diameter_m(data: object) -> float | Quantity | str:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                outer_diameter_m_type_1 = Quantity.from_dict(data)

                return outer_diameter_m_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | Quantity | str, data)

        outer_diameter_m = _parse_outer_diameter_m(d.pop("outer_diameter_m"))

        def _parse_axial_damping_n_s_m(data: object) -> float | Quantity | str | Unset:
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                axial_damping_n_s_m_type_1 = Quantity.from_dict(data)

                return axial_damping_n_s_m_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | Quantity | str | Unset, data)

        axial_damping_n_s_m = _parse_axial_damping_n_s_m(d.pop("axial_damping_n_s_m", UNSET))

        def _parse_density_kg_m3(data: object) -> float | Quantity | str | Unset:
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                density_kg_m3_type_1 = Quantity.from_dict(data)

                return density_kg_m3_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | Quantity | str | Unset, data)

        density_kg_m3 = _parse_density_kg_m3(d.pop("density_kg_m3", UNSET))

        kind = cast(Literal["shock_sub"] | Unset, d.pop("kind", UNSET))
        if kind != "shock_sub" and not isinstance(kind, Unset):
            raise ValueError(f"kind must match const 'shock_sub', got '{kind}'")

        def _parse_mass_eccentricity_m(data: object) -> float | Quantity | str | Unset:
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                mass_eccentricity_m_type_1 = Quantity.from_dict(data)

                return mass_eccentricity_m_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | Quantity | str | Unset, data)

        mass_eccentricity_m = _parse_mass_eccentricity_m(d.pop("mass_eccentricity_m", UNSET))

        def _parse_youngs_modulus_pa(data: object) -> float | Quantity | str | Unset:
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                youngs_modulus_pa_type_1 = Quantity.from_dict(data)

                return youngs_modulus_pa_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(float | Quantity | str | Unset, data)

        youngs_modulus_pa = _parse_youngs_modulus_pa(d.pop("youngs_modulus_pa", UNSET))

        shock_sub = cls(
            axial_stiffness_n_m=axial_stiffness_n_m,
            inner_diameter_m=inner_diameter_m,
            length_m=length_m,
            outer_diameter_m=outer_diameter_m,
            axial_damping_n_s_m=axial_damping_n_s_m,
            density_kg_m3=density_kg_m3,
            kind=kind,
            mass_eccentricity_m=mass_eccentricity_m,
            youngs_modulus_pa=youngs_modulus_pa,
        )

        return shock_sub

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.tubular_import_well import TubularImportWell


T = TypeVar("T", bound="TubularImport")


@_attrs_define
class TubularImport:
    """A tubular with the well data it does not carry (the JSON form of /v1/cases/import).

    Attributes:
        tubular (str): The WITSML Tubular document (XML text).
        well (TubularImportWell | Unset): The case blocks the tubular does not carry: wellbore, operation, and
            optionally simulation, resonance, name, description, and vard_tool / shock_sub settings (force_amplitude_n,
            frequency_hz, axial_stiffness_n_m, axial_damping_n_s_m) for those tools; quantities with units allowed.
    """

    tubular: str
    well: TubularImportWell | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        tubular = self.tubular

        well: dict[str, Any] | Unset = UNSET
        if not isinstance(self.well, Unset):
            well = self.well.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "tubular": tubular,
            }
        )
        if well is not UNSET:
            field_dict["well"] = well

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.tubular_import_well import TubularImportWell  # noqa: PLC0415

        d = dict(src_dict)
        tubular = d.pop("tubular")

        _well = d.pop("well", UNSET)
        well: TubularImportWell | Unset
        if isinstance(_well, Unset):
            well = UNSET
        else:
            well = TubularImportWell.from_dict(_well)

        tubular_import = cls(
            tubular=tubular,
            well=well,
        )

        tubular_import.additional_properties = d
        return tubular_import

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties

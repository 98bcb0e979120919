from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.case import Case


T = TypeVar("T", bound="ImportedCase")


@_attrs_define
class ImportedCase:
    """A case read from a WITSML tubular, and how its components were read.

    Attributes:
        case (Case): A drillstring case: wellbore, string from the bit upward, operation and settings.
        import_notes (list[str]): How the tubular was read: its version, the order of its components, each tool the
            model has no kind for and the kind it was given, values taken from elsewhere (text).
    """

    case: Case
    import_notes: list[str]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        case = self.case.to_dict()

        import_notes = self.import_notes

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "case": case,
                "import_notes": import_notes,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.case import Case  # noqa: PLC0415

        d = dict(src_dict)
        case = Case.from_dict(d.pop("case"))

        import_notes = cast(list[str], d.pop("import_notes"))

        imported_case = cls(
            case=case,
            import_notes=import_notes,
        )

        imported_case.additional_properties = d
        return imported_case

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

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.case import Case
    from ..models.constraints import Constraints
    from ..models.options import Options
    from ..models.variables import Variables


T = TypeVar("T", bound="OptimizeRequest")


@_attrs_define
class OptimizeRequest:
    """
    Attributes:
        case (Case): A drillstring case: wellbore, string from the bit upward, operation and settings.
        variables (Variables):
        constraints (Constraints | Unset):
        options (Options | Unset):
    """

    case: Case
    variables: Variables
    constraints: Constraints | Unset = UNSET
    options: Options | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        case = self.case.to_dict()

        variables = self.variables.to_dict()

        constraints: dict[str, Any] | Unset = UNSET
        if not isinstance(self.constraints, Unset):
            constraints = self.constraints.to_dict()

        options: dict[str, Any] | Unset = UNSET
        if not isinstance(self.options, Unset):
            options = self.options.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "case": case,
                "variables": variables,
            }
        )
        if constraints is not UNSET:
            field_dict["constraints"] = constraints
        if options is not UNSET:
            field_dict["options"] = options

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.case import Case  # noqa: PLC0415
        from ..models.constraints import Constraints  # noqa: PLC0415
        from ..models.options import Options  # noqa: PLC0415
        from ..models.variables import Variables  # noqa: PLC0415

        d = dict(src_dict)
        case = Case.from_dict(d.pop("case"))

        variables = Variables.from_dict(d.pop("variables"))

        _constraints = d.pop("constraints", UNSET)
        constraints: Constraints | Unset
        if isinstance(_constraints, Unset):
            constraints = UNSET
        else:
            constraints = Constraints.from_dict(_constraints)

        _options = d.pop("options", UNSET)
        options: Options | Unset
        if isinstance(_options, Unset):
            options = UNSET
        else:
            options = Options.from_dict(_options)

        optimize_request = cls(
            case=case,
            variables=variables,
            constraints=constraints,
            options=options,
        )

        return optimize_request

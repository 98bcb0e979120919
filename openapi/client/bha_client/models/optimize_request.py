from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.optimize_request_objective import OptimizeRequestObjective, check_optimize_request_objective
from ..models.optimize_request_units import OptimizeRequestUnits, check_optimize_request_units
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.case import Case
    from ..models.constraints import Constraints
    from ..models.options import Options
    from ..models.uncertainty import Uncertainty
    from ..models.variables import Variables


T = TypeVar("T", bound="OptimizeRequest")


@_attrs_define
class OptimizeRequest:
    """
    Attributes:
        case (Case): A drillstring case: wellbore, string from the bit upward, operation and settings.
        variables (Variables):
        constraints (Constraints | Unset):
        objective (OptimizeRequestObjective | Unset): What is minimised: the full simulation's vibration severity (the
            wall force that changes about the static state; in a vertical well the contact severity) or its contact severity
            (the whole wall force, resting included) (text). Default: 'vibration_severity'.
        options (Options | Unset):
        uncertainty (None | Uncertainty | Unset): Robust design: minimise a statistic of the severity over a sample
            (null: the nominal case's severity).
        units (OptimizeRequestUnits | Unset): The result's units: si (default): figures in the SI unit their field
            names; field: every figure field units change as a {value, unit} quantity in its field unit (lengths ft,
            diameters and displacements in, forces lbf, torque ft*lbf, density ppg, stiffness lbf/in; Hz, rpm, s and degrees
            stay numbers) (text). Default: 'si'.
    """

    case: Case
    variables: Variables
    constraints: Constraints | Unset = UNSET
    objective: OptimizeRequestObjective | Unset = "vibration_severity"
    options: Options | Unset = UNSET
    uncertainty: None | Uncertainty | Unset = UNSET
    units: OptimizeRequestUnits | Unset = "si"

    def to_dict(self) -> dict[str, Any]:
        from ..models.uncertainty import Uncertainty  # noqa: PLC0415

        case = self.case.to_dict()

        variables = self.variables.to_dict()

        constraints: dict[str, Any] | Unset = UNSET
        if not isinstance(self.constraints, Unset):
            constraints = self.constraints.to_dict()

        objective: str | Unset = UNSET
        if not isinstance(self.objective, Unset):
            objective = self.objective

        options: dict[str, Any] | Unset = UNSET
        if not isinstance(self.options, Unset):
            options = self.options.to_dict()

        uncertainty: dict[str, Any] | None | Unset
        if isinstance(self.uncertainty, Unset):
            uncertainty = UNSET
        elif isinstance(self.uncertainty, Uncertainty):
            uncertainty = self.uncertainty.to_dict()
        else:
            uncertainty = self.uncertainty

        units: str | Unset = UNSET
        if not isinstance(self.units, Unset):
            units = self.units

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "case": case,
                "variables": variables,
            }
        )
        if constraints is not UNSET:
            field_dict["constraints"] = constraints
        if objective is not UNSET:
            field_dict["objective"] = objective
        if options is not UNSET:
            field_dict["options"] = options
        if uncertainty is not UNSET:
            field_dict["uncertainty"] = uncertainty
        if units is not UNSET:
            field_dict["units"] = units

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.case import Case  # noqa: PLC0415
        from ..models.constraints import Constraints  # noqa: PLC0415
        from ..models.options import Options  # noqa: PLC0415
        from ..models.uncertainty import Uncertainty  # noqa: PLC0415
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

        _objective = d.pop("objective", UNSET)
        objective: OptimizeRequestObjective | Unset
        if isinstance(_objective, Unset):
            objective = UNSET
        else:
            objective = check_optimize_request_objective(_objective)

        _options = d.pop("options", UNSET)
        options: Options | Unset
        if isinstance(_options, Unset):
            options = UNSET
        else:
            options = Options.from_dict(_options)

        def _parse_uncertainty(data: object) -> None | Uncertainty | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                uncertainty_type_0 = Uncertainty.from_dict(data)

                return uncertainty_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Uncertainty | Unset, data)

        uncertainty = _parse_uncertainty(d.pop("uncertainty", UNSET))

        _units = d.pop("units", UNSET)
        units: OptimizeRequestUnits | Unset
        if isinstance(_units, Unset):
            units = UNSET
        else:
            units = check_optimize_request_units(_units)

        optimize_request = cls(
            case=case,
            variables=variables,
            constraints=constraints,
            objective=objective,
            options=options,
            uncertainty=uncertainty,
            units=units,
        )

        return optimize_request

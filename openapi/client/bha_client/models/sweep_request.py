from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.sweep_request_units import SweepRequestUnits, check_sweep_request_units
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.case import Case
    from ..models.grid import Grid
    from ..models.samples import Samples
    from ..models.sweep_options import SweepOptions


T = TypeVar("T", bound="SweepRequest")


@_attrs_define
class SweepRequest:
    """
    Attributes:
        case (Case): A drillstring case: wellbore, string from the bit upward, operation and settings.
        grid (Grid | None | Unset): Inputs swept on a grid (product).
        options (SweepOptions | Unset):
        samples (None | Samples | Unset): Monte Carlo sample.
        units (SweepRequestUnits | Unset): The result's units: si (default): figures in the SI unit their field names;
            field: every figure field units change as a {value, unit} quantity in its field unit (lengths ft, diameters and
            displacements in, forces lbf, torque ft*lbf, density ppg, stiffness lbf/in; Hz, rpm, s and degrees stay numbers)
            (text). Default: 'si'.
    """

    case: Case
    grid: Grid | None | Unset = UNSET
    options: SweepOptions | Unset = UNSET
    samples: None | Samples | Unset = UNSET
    units: SweepRequestUnits | Unset = "si"

    def to_dict(self) -> dict[str, Any]:
        from ..models.grid import Grid  # noqa: PLC0415
        from ..models.samples import Samples  # noqa: PLC0415

        case = self.case.to_dict()

        grid: dict[str, Any] | None | Unset
        if isinstance(self.grid, Unset):
            grid = UNSET
        elif isinstance(self.grid, Grid):
            grid = self.grid.to_dict()
        else:
            grid = self.grid

        options: dict[str, Any] | Unset = UNSET
        if not isinstance(self.options, Unset):
            options = self.options.to_dict()

        samples: dict[str, Any] | None | Unset
        if isinstance(self.samples, Unset):
            samples = UNSET
        elif isinstance(self.samples, Samples):
            samples = self.samples.to_dict()
        else:
            samples = self.samples

        units: str | Unset = UNSET
        if not isinstance(self.units, Unset):
            units = self.units

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "case": case,
            }
        )
        if grid is not UNSET:
            field_dict["grid"] = grid
        if options is not UNSET:
            field_dict["options"] = options
        if samples is not UNSET:
            field_dict["samples"] = samples
        if units is not UNSET:
            field_dict["units"] = units

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.case import Case  # noqa: PLC0415
        from ..models.grid import Grid  # noqa: PLC0415
        from ..models.samples import Samples  # noqa: PLC0415
        from ..models.sweep_options import SweepOptions  # noqa: PLC0415

        d = dict(src_dict)
        case = Case.from_dict(d.pop("case"))

        def _parse_grid(data: object) -> Grid | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                grid_type_0 = Grid.from_dict(data)

                return grid_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Grid | None | Unset, data)

        grid = _parse_grid(d.pop("grid", UNSET))

        _options = d.pop("options", UNSET)
        options: SweepOptions | Unset
        if isinstance(_options, Unset):
            options = UNSET
        else:
            options = SweepOptions.from_dict(_options)

        def _parse_samples(data: object) -> None | Samples | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                samples_type_0 = Samples.from_dict(data)

                return samples_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Samples | Unset, data)

        samples = _parse_samples(d.pop("samples", UNSET))

        _units = d.pop("units", UNSET)
        units: SweepRequestUnits | Unset
        if isinstance(_units, Unset):
            units = UNSET
        else:
            units = check_sweep_request_units(_units)

        sweep_request = cls(
            case=case,
            grid=grid,
            options=options,
            samples=samples,
            units=units,
        )

        return sweep_request

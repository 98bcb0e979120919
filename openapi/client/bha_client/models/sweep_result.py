from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.case import Case
    from ..models.grid_point_statistics import GridPointStatistics
    from ..models.samples import Samples
    from ..models.sweep_point import SweepPoint
    from ..models.sweep_result_grid import SweepResultGrid
    from ..models.sweep_work import SweepWork


T = TypeVar("T", bound="SweepResult")


@_attrs_define
class SweepResult:
    """
    Attributes:
        case (str): The base case's name (text).
        grid (SweepResultGrid): The grid inputs and their values, in the request's order.
        input_ (Case): A drillstring case: wellbore, string from the bit upward, operation and settings.
        points (list[SweepPoint]): Every point: the grid's product (first input outermost), each at every sample.
        samples (None | Samples): The Monte Carlo sample of the request; null: none.
        statistics (list[GridPointStatistics] | None): Per grid point, over its samples; null: no sample.
        work (SweepWork):
        kind (Literal['sweep'] | Unset): The result's kind (text). Default: 'sweep'.
        units (Literal['si'] | Unset): The figures are in SI, the unit their field names say (text). Default: 'si'.
    """

    case: str
    grid: SweepResultGrid
    input_: Case
    points: list[SweepPoint]
    samples: None | Samples
    statistics: list[GridPointStatistics] | None
    work: SweepWork
    kind: Literal["sweep"] | Unset = "sweep"
    units: Literal["si"] | Unset = "si"
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.samples import Samples  # noqa: PLC0415

        case = self.case

        grid = self.grid.to_dict()

        input_ = self.input_.to_dict()

        points = []
        for points_item_data in self.points:
            points_item = points_item_data.to_dict()
            points.append(points_item)

        samples: dict[str, Any] | None
        if isinstance(self.samples, Samples):
            samples = self.samples.to_dict()
        else:
            samples = self.samples

        statistics: list[dict[str, Any]] | None
        if isinstance(self.statistics, list):
            statistics = []
            for statistics_type_0_item_data in self.statistics:
                statistics_type_0_item = statistics_type_0_item_data.to_dict()
                statistics.append(statistics_type_0_item)

        else:
            statistics = self.statistics

        work = self.work.to_dict()

        kind = self.kind

        units = self.units

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "case": case,
                "grid": grid,
                "input": input_,
                "points": points,
                "samples": samples,
                "statistics": statistics,
                "work": work,
            }
        )
        if kind is not UNSET:
            field_dict["kind"] = kind
        if units is not UNSET:
            field_dict["units"] = units

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.case import Case  # noqa: PLC0415
        from ..models.grid_point_statistics import GridPointStatistics  # noqa: PLC0415
        from ..models.samples import Samples  # noqa: PLC0415
        from ..models.sweep_point import SweepPoint  # noqa: PLC0415
        from ..models.sweep_result_grid import SweepResultGrid  # noqa: PLC0415
        from ..models.sweep_work import SweepWork  # noqa: PLC0415

        d = dict(src_dict)
        case = d.pop("case")

        grid = SweepResultGrid.from_dict(d.pop("grid"))

        input_ = Case.from_dict(d.pop("input"))

        points = []
        _points = d.pop("points")
        for points_item_data in _points:
            points_item = SweepPoint.from_dict(points_item_data)

            points.append(points_item)

        def _parse_samples(data: object) -> None | Samples:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                samples_type_0 = Samples.from_dict(data)

                return samples_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Samples, data)

        samples = _parse_samples(d.pop("samples"))

        def _parse_statistics(data: object) -> list[GridPointStatistics] | None:
            if data is None:
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                statistics_type_0 = []
                _statistics_type_0 = data
                for statistics_type_0_item_data in _statistics_type_0:
                    statistics_type_0_item = GridPointStatistics.from_dict(statistics_type_0_item_data)

                    statistics_type_0.append(statistics_type_0_item)

                return statistics_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[GridPointStatistics] | None, data)

        statistics = _parse_statistics(d.pop("statistics"))

        work = SweepWork.from_dict(d.pop("work"))

        kind = cast(Literal["sweep"] | Unset, d.pop("kind", UNSET))
        if kind != "sweep" and not isinstance(kind, Unset):
            raise ValueError(f"kind must match const 'sweep', got '{kind}'")

        units = cast(Literal["si"] | Unset, d.pop("units", UNSET))
        if units != "si" and not isinstance(units, Unset):
            raise ValueError(f"units must match const 'si', got '{units}'")

        sweep_result = cls(
            case=case,
            grid=grid,
            input_=input_,
            points=points,
            samples=samples,
            statistics=statistics,
            work=work,
            kind=kind,
            units=units,
        )

        sweep_result.additional_properties = d
        return sweep_result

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

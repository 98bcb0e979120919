from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.design import Design
    from ..models.severity_statistics import SeverityStatistics


T = TypeVar("T", bound="EvaluationRecord")


@_attrs_define
class EvaluationRecord:
    """One fully simulated design of the search.

    Attributes:
        bit_dynamic_amplitude_n (float | None): Of its full simulation, N.
        design (Design): Values of the request's design variables (absent ones null or empty).
        feasible (bool): Every constraint met, the bit-force floor on the simulation.
        in_box (bool): Inside the request's bounds (the baseline may not be).
        message (str): Its simulation's message, or why it could not run (text).
        objective_n (float | None): What is minimised: that, or the statistic over the sample, N.
        predicted_n (float | None): The surrogate's objective there before it was simulated, N.
        sample (None | SeverityStatistics): Robust design: statistics of its sample (N).
        severity_n (float | None): The objective's severity of its nominal full simulation, N.
        source (str): baseline, screened, surrogate minimum or exploration: why it was simulated.
        violation (float): Largest scaled violation of margins and spacing (ratio; 0: met).
        predicted_interval_n (list[float] | None | Unset): The surrogate's stated interval there before it was simulated
            (2 standard deviations either side of its mean), low and high, N; null for the designs it did not propose (and
            in results stored before it was recorded).
    """

    bit_dynamic_amplitude_n: float | None
    design: Design
    feasible: bool
    in_box: bool
    message: str
    objective_n: float | None
    predicted_n: float | None
    sample: None | SeverityStatistics
    severity_n: float | None
    source: str
    violation: float
    predicted_interval_n: list[float] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.severity_statistics import SeverityStatistics  # noqa: PLC0415

        bit_dynamic_amplitude_n: float | None
        bit_dynamic_amplitude_n = self.bit_dynamic_amplitude_n

        design = self.design.to_dict()

        feasible = self.feasible

        in_box = self.in_box

        message = self.message

        objective_n: float | None
        objective_n = self.objective_n

        predicted_n: float | None
        predicted_n = self.predicted_n

        sample: dict[str, Any] | None
        if isinstance(self.sample, SeverityStatistics):
            sample = self.sample.to_dict()
        else:
            sample = self.sample

        severity_n: float | None
        severity_n = self.severity_n

        source = self.source

        violation = self.violation

        predicted_interval_n: list[float] | None | Unset
        if isinstance(self.predicted_interval_n, Unset):
            predicted_interval_n = UNSET
        elif isinstance(self.predicted_interval_n, list):
            predicted_interval_n = self.predicted_interval_n

        else:
            predicted_interval_n = self.predicted_interval_n

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "bit_dynamic_amplitude_n": bit_dynamic_amplitude_n,
                "design": design,
                "feasible": feasible,
                "in_box": in_box,
                "message": message,
                "objective_n": objective_n,
                "predicted_n": predicted_n,
                "sample": sample,
                "severity_n": severity_n,
                "source": source,
                "violation": violation,
            }
        )
        if predicted_interval_n is not UNSET:
            field_dict["predicted_interval_n"] = predicted_interval_n

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.design import Design  # noqa: PLC0415
        from ..models.severity_statistics import SeverityStatistics  # noqa: PLC0415

        d = dict(src_dict)

        def _parse_bit_dynamic_amplitude_n(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        bit_dynamic_amplitude_n = _parse_bit_dynamic_amplitude_n(d.pop("bit_dynamic_amplitude_n"))

        design = Design.from_dict(d.pop("design"))

        feasible = d.pop("feasible")

        in_box = d.pop("in_box")

        message = d.pop("message")

        def _parse_objective_n(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        objective_n = _parse_objective_n(d.pop("objective_n"))

        def _parse_predicted_n(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        predicted_n = _parse_predicted_n(d.pop("predicted_n"))

        def _parse_sample(data: object) -> None | SeverityStatistics:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                sample_type_0 = SeverityStatistics.from_dict(data)

                return sample_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SeverityStatistics, data)

        sample = _parse_sample(d.pop("sample"))

        def _parse_severity_n(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        severity_n = _parse_severity_n(d.pop("severity_n"))

        source = d.pop("source")

        violation = d.pop("violation")

        def _parse_predicted_interval_n(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                predicted_interval_n_type_0 = cast(list[float], data)

                return predicted_interval_n_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        predicted_interval_n = _parse_predicted_interval_n(d.pop("predicted_interval_n", UNSET))

        evaluation_record = cls(
            bit_dynamic_amplitude_n=bit_dynamic_amplitude_n,
            design=design,
            feasible=feasible,
            in_box=in_box,
            message=message,
            objective_n=objective_n,
            predicted_n=predicted_n,
            sample=sample,
            severity_n=severity_n,
            source=source,
            violation=violation,
            predicted_interval_n=predicted_interval_n,
        )

        evaluation_record.additional_properties = d
        return evaluation_record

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

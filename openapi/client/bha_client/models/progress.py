from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.progress_unit import ProgressUnit, check_progress_unit
from ..types import UNSET, Unset

T = TypeVar("T", bound="Progress")


@_attrs_define
class Progress:
    """
    Attributes:
        done (int): Steps finished (count, in unit).
        fraction (float): done / total (ratio, 0 to 1).
        total (int): Steps the job runs at most (count, in unit).
        unit (ProgressUnit): What is counted: full simulations of designs (optimize; the total is the request's
            max_evaluations, a search may stop sooner), sweep points (sweep) or the one run of a simulate (text).
        best_severity_n (float | None | Unset): Least full-simulation contact severity of a feasible design so far, N.
        elapsed_s (float | None | Unset): Time since the job started, s.
        phase (None | str | Unset): What an optimization is doing: screening, initial designs, search, confirming (text;
            null for other jobs).
        round_ (int | None | Unset): Search rounds finished (count).
    """

    done: int
    fraction: float
    total: int
    unit: ProgressUnit
    best_severity_n: float | None | Unset = UNSET
    elapsed_s: float | None | Unset = UNSET
    phase: None | str | Unset = UNSET
    round_: int | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        done = self.done

        fraction = self.fraction

        total = self.total

        unit: str = self.unit

        best_severity_n: float | None | Unset
        if isinstance(self.best_severity_n, Unset):
            best_severity_n = UNSET
        else:
            best_severity_n = self.best_severity_n

        elapsed_s: float | None | Unset
        if isinstance(self.elapsed_s, Unset):
            elapsed_s = UNSET
        else:
            elapsed_s = self.elapsed_s

        phase: None | str | Unset
        if isinstance(self.phase, Unset):
            phase = UNSET
        else:
            phase = self.phase

        round_: int | None | Unset
        if isinstance(self.round_, Unset):
            round_ = UNSET
        else:
            round_ = self.round_

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "done": done,
                "fraction": fraction,
                "total": total,
                "unit": unit,
            }
        )
        if best_severity_n is not UNSET:
            field_dict["best_severity_n"] = best_severity_n
        if elapsed_s is not UNSET:
            field_dict["elapsed_s"] = elapsed_s
        if phase is not UNSET:
            field_dict["phase"] = phase
        if round_ is not UNSET:
            field_dict["round"] = round_

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        done = d.pop("done")

        fraction = d.pop("fraction")

        total = d.pop("total")

        unit = check_progress_unit(d.pop("unit"))

        def _parse_best_severity_n(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        best_severity_n = _parse_best_severity_n(d.pop("best_severity_n", UNSET))

        def _parse_elapsed_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        elapsed_s = _parse_elapsed_s(d.pop("elapsed_s", UNSET))

        def _parse_phase(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        phase = _parse_phase(d.pop("phase", UNSET))

        def _parse_round_(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        round_ = _parse_round_(d.pop("round", UNSET))

        progress = cls(
            done=done,
            fraction=fraction,
            total=total,
            unit=unit,
            best_severity_n=best_severity_n,
            elapsed_s=elapsed_s,
            phase=phase,
            round_=round_,
        )

        progress.additional_properties = d
        return progress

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

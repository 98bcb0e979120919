from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.health_spool import HealthSpool, check_health_spool

T = TypeVar("T", bound="Health")


@_attrs_define
class Health:
    """
    Attributes:
        database_bytes (int | None): Size of the job database, bytes (SQLite: its main file's pages, without the WAL;
            PostgreSQL: pg_database_size; null for another database).
        spool (HealthSpool): Whether the job outcomes the job database refuses (locked or away) can wait in the spool
            directory (BHA_SPOOL_DIR): ok, or not_writable (the log says why; such an outcome is then lost and its job runs
            again) (text).
        spooled_outcomes (int): Job outcomes waiting in the spool directory for the job database (count).
        status (Literal['ok']): 'ok' when the service and its job database answer (text).
    """

    database_bytes: int | None
    spool: HealthSpool
    spooled_outcomes: int
    status: Literal["ok"]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        database_bytes: int | None
        database_bytes = self.database_bytes

        spool: str = self.spool

        spooled_outcomes = self.spooled_outcomes

        status = self.status

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "database_bytes": database_bytes,
                "spool": spool,
                "spooled_outcomes": spooled_outcomes,
                "status": status,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_database_bytes(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        database_bytes = _parse_database_bytes(d.pop("database_bytes"))

        spool = check_health_spool(d.pop("spool"))

        spooled_outcomes = d.pop("spooled_outcomes")

        status = cast(Literal["ok"], d.pop("status"))
        if status != "ok":
            raise ValueError(f"status must match const 'ok', got '{status}'")

        health = cls(
            database_bytes=database_bytes,
            spool=spool,
            spooled_outcomes=spooled_outcomes,
            status=status,
        )

        health.additional_properties = d
        return health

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

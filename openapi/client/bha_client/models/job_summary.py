from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.job_summary_kind import JobSummaryKind, check_job_summary_kind
from ..models.job_summary_status import JobSummaryStatus, check_job_summary_status

if TYPE_CHECKING:
    from ..models.progress import Progress


T = TypeVar("T", bound="JobSummary")


@_attrs_define
class JobSummary:
    """
    Attributes:
        attempts (int): Times a worker started the job (count); re-queued after a restart.
        cached_from (None | str): Id of the succeeded job with the identical request whose result this job carries (no
            new run); null when the job ran itself.
        cancel_requested (bool): A cancellation was asked for; a running job stops on the next poll.
        created_at (str): When the job was accepted, ISO 8601 UTC.
        error (None | str): Why the job failed or timed out (text); null otherwise.
        finished_at (None | str): When the job finished, ISO 8601 UTC.
        id (str): Job id (32 hex digits).
        kind (JobSummaryKind): optimize or sweep (queued jobs), or simulate (a POST /v1/simulate, kept with its result
            for its report) (text).
        owner (str): The client that submitted the job: its token's name (anonymous without tokens, and for jobs stored
            before owners) (text).
        progress (Progress):
        request_sha256 (str): SHA-256 of the canonical JSON of the validated request (hex).
        started_at (None | str): When the current run started, ISO 8601 UTC.
        status (JobSummaryStatus): queued, running, succeeded, failed, cancelled or timed_out (past its time limit, with
            the partial result it had) (text).
    """

    attempts: int
    cached_from: None | str
    cancel_requested: bool
    created_at: str
    error: None | str
    finished_at: None | str
    id: str
    kind: JobSummaryKind
    owner: str
    progress: Progress
    request_sha256: str
    started_at: None | str
    status: JobSummaryStatus
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        attempts = self.attempts

        cached_from: None | str
        cached_from = self.cached_from

        cancel_requested = self.cancel_requested

        created_at = self.created_at

        error: None | str
        error = self.error

        finished_at: None | str
        finished_at = self.finished_at

        id = self.id

        kind: str = self.kind

        owner = self.owner

        progress = self.progress.to_dict()

        request_sha256 = self.request_sha256

        started_at: None | str
        started_at = self.started_at

        status: str = self.status

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "attempts": attempts,
                "cached_from": cached_from,
                "cancel_requested": cancel_requested,
                "created_at": created_at,
                "error": error,
                "finished_at": finished_at,
                "id": id,
                "kind": kind,
                "owner": owner,
                "progress": progress,
                "request_sha256": request_sha256,
                "started_at": started_at,
                "status": status,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.progress import Progress  # noqa: PLC0415

        d = dict(src_dict)
        attempts = d.pop("attempts")

        def _parse_cached_from(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        cached_from = _parse_cached_from(d.pop("cached_from"))

        cancel_requested = d.pop("cancel_requested")

        created_at = d.pop("created_at")

        def _parse_error(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        error = _parse_error(d.pop("error"))

        def _parse_finished_at(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        finished_at = _parse_finished_at(d.pop("finished_at"))

        id = d.pop("id")

        kind = check_job_summary_kind(d.pop("kind"))

        owner = d.pop("owner")

        progress = Progress.from_dict(d.pop("progress"))

        request_sha256 = d.pop("request_sha256")

        def _parse_started_at(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        started_at = _parse_started_at(d.pop("started_at"))

        status = check_job_summary_status(d.pop("status"))

        job_summary = cls(
            attempts=attempts,
            cached_from=cached_from,
            cancel_requested=cancel_requested,
            created_at=created_at,
            error=error,
            finished_at=finished_at,
            id=id,
            kind=kind,
            owner=owner,
            progress=progress,
            request_sha256=request_sha256,
            started_at=started_at,
            status=status,
        )

        job_summary.additional_properties = d
        return job_summary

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

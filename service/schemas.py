"""Response documents of the service (pydantic v2); every field says its unit."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from documents.case import Case
from documents.results.documents import read_result
from documents.results.optimization import OptimizationResult
from documents.results.simulation import SimulationResult
from documents.results.sweep import SweepResult
from documents.results.units import FieldUnitsResult, Units, in_units
from service.store import Job

JobStatus = Literal["queued", "running", "succeeded", "failed", "cancelled", "timed_out"]
JobKind = Literal["optimize", "sweep", "simulate"]
PROGRESS_UNIT = {"optimize": "evaluations", "sweep": "points", "simulate": "runs"}
JobResult = Annotated[
    OptimizationResult | SweepResult | SimulationResult, Field(discriminator="kind")
]


class _Response(BaseModel):
    model_config = ConfigDict(frozen=True)


class ImportedCase(_Response):
    """A case read from a WITSML tubular, and how its components were read."""

    case: Case = Field(description="The case document (SI units), accepted by /v1/simulate.")
    import_notes: list[str] = Field(
        description="How the tubular was read: its version, the order of its components, "
        "each tool the model has no kind for and the kind it was given, values taken from "
        "elsewhere (text)."
    )


class TubularImport(_Response):
    """A tubular with the well data it does not carry (the JSON form of /v1/cases/import)."""

    tubular: str = Field(
        max_length=5_000_000, description="The WITSML Tubular document (XML text)."
    )
    well: dict[str, Any] = Field(
        default_factory=dict,
        description="The case blocks the tubular does not carry: wellbore, operation, and "
        "optionally simulation, resonance, name, description, and vard_tool / shock_sub "
        "settings (force_amplitude_n, frequency_hz, axial_stiffness_n_m, axial_damping_n_s_m) "
        "for those tools; quantities with units allowed.",
    )


class Health(_Response):
    status: Literal["ok"] = Field(
        description="'ok' when the service and its job database answer (text)."
    )
    database_bytes: int | None = Field(
        description="Size of the job database, bytes (SQLite: its main file's pages, without "
        "the WAL; PostgreSQL: pg_database_size; null for another database)."
    )
    spool: Literal["ok", "not_writable"] = Field(
        description="Whether the job outcomes the job database refuses (locked or away) can "
        "wait in the spool directory (BHA_SPOOL_DIR): ok, or not_writable (the log says why; "
        "such an outcome is then lost and its job runs again) (text)."
    )
    spooled_outcomes: int = Field(
        description="Job outcomes waiting in the spool directory for the job database (count)."
    )


class Progress(_Response):
    unit: Literal["evaluations", "points", "runs"] = Field(
        description="What is counted: full simulations of designs (optimize; the total is "
        "the request's max_evaluations, a search may stop sooner), sweep points (sweep) or "
        "the one run of a simulate (text)."
    )
    done: int = Field(description="Steps finished (count, in unit).")
    total: int = Field(description="Steps the job runs at most (count, in unit).")
    fraction: float = Field(description="done / total (ratio, 0 to 1).")
    phase: str | None = Field(
        default=None,
        description="What an optimization is doing: screening, initial designs, search, "
        "confirming (text; null for other jobs).",
    )
    round: int | None = Field(default=None, description="Search rounds finished (count).")
    best_severity_n: float | None = Field(
        default=None,
        description="Least full-simulation contact severity of a feasible design so far, N.",
    )
    elapsed_s: float | None = Field(default=None, description="Time since the job started, s.")


class JobSummary(_Response):
    id: str = Field(description="Job id (32 hex digits).")
    kind: JobKind = Field(
        description="optimize or sweep (queued jobs), or simulate (a POST /v1/simulate, "
        "kept with its result for its report) (text)."
    )
    status: JobStatus = Field(
        description="queued, running, succeeded, failed, cancelled or timed_out (past its "
        "time limit, with the partial result it had) (text)."
    )
    progress: Progress = Field(description="How far the job is (counts and ratio).")
    attempts: int = Field(
        description="Times a worker started the job (count); re-queued after a restart."
    )
    cancel_requested: bool = Field(
        description="A cancellation was asked for; a running job stops on the next poll."
    )
    created_at: str = Field(description="When the job was accepted, ISO 8601 UTC.")
    started_at: str | None = Field(description="When the current run started, ISO 8601 UTC.")
    finished_at: str | None = Field(description="When the job finished, ISO 8601 UTC.")
    error: str | None = Field(description="Why the job failed or timed out (text); null otherwise.")
    cached_from: str | None = Field(
        description="Id of the succeeded job with the identical request whose result this "
        "job carries (no new run); null when the job ran itself."
    )
    request_sha256: str = Field(
        description="SHA-256 of the canonical JSON of the validated request (hex)."
    )
    owner: str = Field(
        description="The client that submitted the job: its token's name (anonymous "
        "without tokens, and for jobs stored before owners) (text)."
    )


class JobDetail(JobSummary):
    result: JobResult | FieldUnitsResult | None = Field(
        description="The job's result once it finished with one, told apart by its kind: "
        "an optimization (optimize), a sweep (sweep) or a simulation (simulate); SI units "
        "as named in their fields, or in field units when asked (units); a timed_out "
        "job's is partial (status time_limit, or points not_run); null otherwise."
    )


class JobPage(_Response):
    items: list[JobSummary] = Field(description="The jobs of this page, newest first.")
    total: int = Field(description="Jobs matching the query, over all pages (count).")
    limit: int = Field(description="Page size asked for (count).")
    offset: int = Field(description="Jobs skipped before this page (count).")


def summary(job: Job) -> dict[str, Any]:
    """The JobSummary fields of a stored job."""
    total = max(job.starts_total, 1)
    return {
        "id": job.id,
        "kind": job.kind,
        "status": job.status,
        "progress": {
            "unit": PROGRESS_UNIT[job.kind],
            "done": job.starts_done,
            "total": job.starts_total,
            "fraction": min(job.starts_done / total, 1.0),
            **{
                k: (job.progress_detail or {}).get(k)
                for k in ("phase", "round", "best_severity_n", "elapsed_s")
            },
        },
        "attempts": job.attempts,
        "cancel_requested": job.cancel_requested,
        "created_at": job.created_at,
        "started_at": job.started_at,
        "finished_at": job.finished_at,
        "error": job.error,
        "cached_from": job.cached_from,
        "request_sha256": job.request_sha256,
        "owner": job.owner,
    }


def detail(job: Job, units: Units = "si") -> JobDetail:
    """The job with its typed result (a stored older document upgraded, results.legacy),
    in `units`."""
    if job.result is None:
        return JobDetail(**summary(job), result=None)
    result = read_result(job.result, job.kind)
    shown = result if units == "si" else in_units(result.to_dict(), units)
    return JobDetail(**summary(job), result=shown)

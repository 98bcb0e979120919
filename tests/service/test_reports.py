"""Job reports through the real app and real report processes: a render over
BHA_REPORT_TIME_LIMIT_S is a JSON 504 and its process is replaced; a job's report is
rendered once per format and units and then served from the cache (renders are counted
by the pool; the least recently used dropped past BHA_MAX_CACHED_REPORTS), never for a
deleted job, and anew for a job whose result changed."""

from __future__ import annotations

import asyncio
import dataclasses
import multiprocessing

from model.examples import short_case
from service import store
from service.reports import ReportPool


def _report_processes() -> list[int]:
    return [p.pid for p in multiprocessing.active_children() if p.name == "bha-report"]


def _simulated(client) -> str:
    """The report address of a kept simulation of a short case."""
    simulated = client.post("/v1/simulate", json=short_case(0.2))
    assert simulated.status_code == 200, simulated.text
    return simulated.headers["Content-Location"] + "/report"


def test_a_render_over_the_time_limit_is_a_504_and_the_next_one_renders(make_client):
    client = make_client(report_time_limit_s=0.01, report_processes=1)
    report = _simulated(client)
    late = client.get(report)
    assert late.status_code == 504, late.text
    (item,) = late.json()["detail"]
    assert item["loc"] == ["server"] and item["type"] == "report_time_limit"
    assert item["msg"] == (
        "the report took longer than 0.01 s (BHA_REPORT_TIME_LIMIT_S) and was stopped"
    )
    assert _report_processes() == []  # the render's process was ended
    pool: ReportPool = client.app.state.reports
    pool.time_limit_s = 120.0  # the same pool, with room for a render
    rendered = client.get(report)
    assert rendered.status_code == 200 and "<svg" in rendered.text
    assert len(_report_processes()) == 1  # a fresh process took the slot
    assert pool.renders == 2 and len(pool.cache) == 1  # the stopped render kept nothing


def test_a_report_renders_once_per_format_and_units_and_never_for_a_deleted_job(make_client):
    client = make_client(report_processes=1, max_cached_reports=3)
    pool: ReportPool = client.app.state.reports
    report = _simulated(client)
    first = client.get(report)
    assert first.status_code == 200 and pool.renders == 1
    again = client.get(report)
    assert again.content == first.content and pool.renders == 1  # from the cache
    assert client.get(report, params={"units": "field"}).status_code == 200
    assert client.get(report, params={"format": "pdf"}).content.startswith(b"%PDF")
    assert pool.renders == 3
    assert client.get(report, params={"units": "field"}).status_code == 200
    assert client.get(report, headers={"Accept": "application/pdf"}).status_code == 200
    assert pool.renders == 3 and len(pool.cache) == 3
    pdf_field = client.get(report, params={"format": "pdf", "units": "field"})
    assert pdf_field.status_code == 200 and pool.renders == 4 and len(pool.cache) == 3
    assert client.get(report).content == first.content  # the least recently used: dropped
    assert pool.renders == 5

    assert client.delete(report.removesuffix("/report")).status_code == 200
    gone = client.get(report)
    assert gone.status_code == 404 and gone.json()["detail"][0]["type"] == "not_found"
    assert pool.renders == 5


def test_a_job_finished_anew_or_under_another_version_renders_anew(client):
    job_id = _simulated(client).split("/")[-2]
    job = store.get(client.app.state.engine, job_id)
    renamed = {**job.result, "case": "renamed-after-a-rerun"}
    rerun = dataclasses.replace(job, finished_at=store.now(60.0), result=renamed)
    pool = ReportPool(1)

    async def reports() -> list[bytes]:
        return [
            await pool.report(job, "html", "si"),
            await pool.report(job, "html", "si"),
            await pool.report(rerun, "html", "si"),
            await pool.report(dataclasses.replace(job, version="src-another"), "html", "si"),
        ]

    try:
        first, again, rerendered, other_version = asyncio.run(reports())
    finally:
        pool.stop()
    assert pool.renders == 3
    assert first == again == other_version
    assert b"renamed-after-a-rerun" in rerendered and b"renamed" not in first

"""Fair queues, the cached-request path, the version-keyed cache, retention and health
over the in-process client."""

from __future__ import annotations

import pytest
from sqlalchemy import create_engine

from model.compile_options import compiler
from model.examples import short_case
from service import store
from service.processes import BLAS_THREAD_VARIABLES
from service.settings import Settings
from service.version import code_version, result_version
from service.worker import purge
from tests.service.examples import tiny_sweep


def _raw(engine, job_id: str, column: str):
    with engine.connect() as conn:
        return conn.execute(
            store.select(store.jobs.c[column]).where(store.jobs.c.id == job_id)
        ).scalar_one()


def test_a_client_over_its_queue_limit_gets_a_429_with_retry_after(make_client):
    client = make_client(max_queued_jobs_per_owner=2, queue_retry_after_s=7)
    for rpm in (50.0, 60.0):
        assert client.post("/v1/sweeps", json=tiny_sweep(rpm)).status_code == 202
    response = client.post("/v1/sweeps", json=tiny_sweep(70.0))
    assert response.status_code == 429 and response.headers["Retry-After"] == "7"
    (item,) = response.json()["detail"]
    assert item["loc"] == ["queue"] and item["type"] == "owner_queue_full"
    assert "BHA_MAX_QUEUED_JOBS_PER_OWNER = 2" in item["msg"]


def test_a_cached_job_shows_its_source_result_without_a_copy(make_client, tiny_sweep_result):
    client = make_client()
    engine = client.app.state.engine
    first = client.post("/v1/sweeps", json=tiny_sweep(50.0)).json()
    assert _raw(engine, first["id"], "version") == result_version(client.app.state.settings)
    assert store.finish(engine, store.claim_next(engine), tiny_sweep_result)
    posted = client.post("/v1/sweeps", json=tiny_sweep(50.0))
    again = posted.json()
    assert again["status"] == "succeeded" and again["cached_from"] == first["id"]
    assert "result" not in again and posted.headers["location"] == f"/v1/jobs/{again['id']}"
    assert _raw(engine, again["id"], "result") is None
    shown = client.get(posted.headers["location"]).json()["result"]
    assert shown == client.get(f"/v1/jobs/{first['id']}").json()["result"] is not None
    deleted = client.delete(f"/v1/jobs/{first['id']}")  # the source goes, its result stays
    assert deleted.status_code == 200 and deleted.json()["id"] == first["id"]
    assert client.get(f"/v1/jobs/{first['id']}").status_code == 404
    assert client.get(f"/v1/jobs/{again['id']}").json()["result"] == shown
    page = client.get("/v1/jobs").json()
    assert [j["id"] for j in page["items"]] == [again["id"]] and "result" not in page["items"][0]


def test_a_result_of_another_code_version_is_no_cache_hit(make_client, tiny_sweep_result):
    client = make_client()
    engine = client.app.state.engine
    first = client.post("/v1/sweeps", json=tiny_sweep(50.0)).json()
    assert store.finish(engine, store.claim_next(engine), tiny_sweep_result)
    with engine.begin() as conn:  # as if computed by an older model
        conn.execute(store.jobs.update().values(version="src-0000000000000000"))
    again = client.post("/v1/sweeps", json=tiny_sweep(50.0)).json()
    assert again["status"] == "queued" and again["cached_from"] is None
    assert again["request_sha256"] == first["request_sha256"]


NUMBER_SETTINGS = {"compile"}  # the settings that change a result's numbers


def _other(value):
    """A value of the same kind as ``value`` but different."""
    if isinstance(value, bool):
        return not value
    if isinstance(value, int | float):
        return value + 1
    if isinstance(value, str):
        return value + "x"
    return (*value, "x")


def _one_blas_thread(monkeypatch) -> None:
    for name in BLAS_THREAD_VARIABLES:
        monkeypatch.delenv(name, raising=False)


def test_the_result_version_holds_the_settings_that_change_numbers(monkeypatch):
    _one_blas_thread(monkeypatch)
    interpreted = Settings(compile="off")
    assert result_version(interpreted) == code_version() + "+compile-off+blas-1"
    for name in Settings.model_fields.keys() - NUMBER_SETTINGS:  # the rest change none
        other = interpreted.model_copy(update={name: _other(getattr(interpreted, name))})
        assert result_version(other) == result_version(interpreted), name
    if compiler() is not None:
        versions = {result_version(Settings(compile=m)) for m in ("off", "wait", "background")}
        assert len(versions) == 3
    monkeypatch.setenv("CC", "/nonexistent/cc")  # no compiler: every mode runs interpreted
    assert result_version(Settings(compile="wait")) == result_version(interpreted)


def test_the_result_version_holds_the_blas_threads_of_the_service_s_processes(monkeypatch):
    _one_blas_thread(monkeypatch)
    settings = Settings(compile="off")
    one = result_version(settings)
    monkeypatch.setenv("OMP_NUM_THREADS", "01")  # one thread, said otherwise
    assert result_version(settings) == one
    monkeypatch.setenv("OPENBLAS_NUM_THREADS", "4")
    assert result_version(settings) == code_version() + "+compile-off+blas-4.1.1"
    for name in BLAS_THREAD_VARIABLES:
        monkeypatch.setenv(name, "4")
    assert result_version(settings).endswith("+blas-4")
    monkeypatch.setenv("OMP_NUM_THREADS", "4,2")  # nested OpenMP levels: by their hash
    version = result_version(settings)
    assert version != one and len(version) <= 64 and "4,2" not in version  # store column


def test_a_service_on_other_blas_threads_does_not_answer_from_the_cache(
    make_client, tiny_sweep_result, monkeypatch
):
    """The same request again, once the service's processes run on 2 BLAS threads: queued,
    not answered from the result computed on one; back on one, answered from it."""
    _one_blas_thread(monkeypatch)
    client = make_client()
    engine = client.app.state.engine
    first = client.post("/v1/sweeps", json=tiny_sweep(50.0)).json()
    assert store.finish(engine, store.claim_next(engine), tiny_sweep_result)
    monkeypatch.setenv("OPENBLAS_NUM_THREADS", "2")
    other = client.post("/v1/sweeps", json=tiny_sweep(50.0)).json()
    assert other["status"] == "queued" and other["cached_from"] is None
    monkeypatch.setenv("OPENBLAS_NUM_THREADS", "1")
    assert client.post("/v1/sweeps", json=tiny_sweep(50.0)).json()["cached_from"] == first["id"]


@pytest.mark.skipif(compiler() is None, reason="no C compiler: every mode runs interpreted")
def test_services_whose_settings_change_numbers_do_not_answer_each_other(
    make_client, tiny_sweep_result
):
    """Two services on one database, one running the interpreted model, one the compiled:
    neither answers the other's requests from the cache; one whose settings differ in
    nothing that changes numbers does."""
    interpreted, compiled = make_client(compile="off"), make_client(compile="wait")
    engine = interpreted.app.state.engine
    first = interpreted.post("/v1/sweeps", json=tiny_sweep(50.0)).json()
    assert store.finish(engine, store.claim_next(engine), tiny_sweep_result)
    other = compiled.post("/v1/sweeps", json=tiny_sweep(50.0)).json()
    assert other["status"] == "queued" and other["cached_from"] is None
    assert other["request_sha256"] == first["request_sha256"]
    assert store.finish(engine, store.claim_next(engine), tiny_sweep_result)
    assert compiled.post("/v1/sweeps", json=tiny_sweep(50.0)).json()["cached_from"] == other["id"]
    assert (
        interpreted.post("/v1/sweeps", json=tiny_sweep(50.0)).json()["cached_from"] == first["id"]
    )
    alike = make_client(compile="off", max_connections=8, max_built_models=2)
    assert alike.post("/v1/sweeps", json=tiny_sweep(50.0)).json()["cached_from"] == first["id"]


def test_cache_false_runs_afresh_and_no_worker_answers_it_from_the_cache(
    make_client, tiny_sweep_result
):
    """?cache=false: queued though an identical request succeeded, and the worker that
    claims it runs it rather than answering it from that job."""
    from service.worker import _next_job

    client = make_client()
    engine = client.app.state.engine
    client.post("/v1/sweeps", json=tiny_sweep(50.0))
    assert store.finish(engine, store.claim_next(engine), tiny_sweep_result)
    fresh = client.post("/v1/sweeps?cache=false", json=tiny_sweep(50.0)).json()
    assert fresh["status"] == "queued" and fresh["cached_from"] is None
    settings = client.app.state.settings.model_copy(update={"poll_interval_s": 0.1})
    assert _next_job(engine, settings, lambda: False)
    done = client.get(f"/v1/jobs/{fresh['id']}").json()
    assert done["status"] == "succeeded" and done["cached_from"] is None and done["attempts"] == 1


def test_workers_purge_expired_jobs(make_client, tmp_path):
    client = make_client()
    engine = client.app.state.engine
    response = client.post("/v1/simulate", json=short_case(0.01))
    kept = response.headers["Content-Location"].rsplit("/", 1)[1]
    settings = Settings(database_url=f"sqlite:///{tmp_path}/jobs.db", purge_batch=5)
    assert purge(engine, settings) == 0  # kept for a day
    with engine.begin() as conn:
        conn.execute(store.jobs.update().values(finished_at=store.now(-2 * 86400)))
    assert purge(engine, settings) == 1
    assert client.get(f"/v1/jobs/{kept}").status_code == 404


def test_healthz_is_503_when_the_database_does_not_answer(make_client, tmp_path):
    client = make_client()
    assert client.get("/healthz").json()["database_bytes"] > 0
    client.app.state.engine = create_engine(f"sqlite:///{tmp_path}/missing/dir/x.db")
    response = client.get("/healthz")
    assert response.status_code == 503
    assert response.json()["detail"][0]["type"] == "database_unavailable"

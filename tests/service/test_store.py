"""The job store: atomic claims, restart re-queueing with an attempt limit, the cache."""

from __future__ import annotations

from service import store


def _engine(tmp_path):
    return store.connect(f"sqlite:///{tmp_path}/sub/jobs.db")  # the folder is created


def test_claim_takes_the_oldest_queued_job_once(tmp_path):
    engine = _engine(tmp_path)
    first = store.create(engine, {"n": 1}, "a")
    second = store.create(engine, {"n": 2}, "b")
    claimed = store.claim_next(engine)
    assert claimed.id == first.id and claimed.status == "running" and claimed.attempts == 1
    assert store.claim_next(engine).id == second.id
    assert store.claim_next(engine) is None


def test_jobs_left_running_are_requeued_then_failed_after_three_attempts(tmp_path):
    engine = _engine(tmp_path)
    job = store.create(engine, {"n": 1}, "a")
    for attempt in (1, 2):
        assert store.claim_next(engine).attempts == attempt  # then the service dies
        assert store.requeue_running(engine, max_attempts=3)["requeued"] == 1
        assert store.get(engine, job.id).status == "queued"
    store.claim_next(engine)
    assert store.requeue_running(engine, max_attempts=3)["failed"] == 1
    failed = store.get(engine, job.id)
    assert failed.status == "failed" and "interrupted 3 times" in failed.error


def test_a_stale_worker_cannot_write_over_a_new_attempt(tmp_path):
    engine = _engine(tmp_path)
    store.create(engine, {"n": 1}, "a")
    stale = store.claim_next(engine)
    store.requeue_running(engine, max_attempts=3)
    fresh = store.claim_next(engine)
    assert not store.finish(engine, stale, {"old": True})
    assert store.finish(engine, fresh, {"new": True})
    assert store.get(engine, fresh.id).result == {"new": True}


def test_cancel_of_a_running_job_is_a_request_the_restart_honours(tmp_path):
    engine = _engine(tmp_path)
    job = store.create(engine, {"n": 1}, "a")
    store.claim_next(engine)
    assert store.cancel(engine, job.id).status == "running"
    assert store.cancel_requested(engine, job.id)
    assert store.requeue_running(engine, max_attempts=3)["cancelled"] == 1
    assert store.get(engine, job.id).status == "cancelled"


def test_cached_job_is_born_succeeded(tmp_path):
    engine = _engine(tmp_path)
    job = store.create(engine, {"n": 1}, "h", starts_total=2)
    store.finish(engine, store.claim_next(engine), {"status": "optimal"})
    hit = store.find_succeeded(engine, "h", "optimize", store.ANONYMOUS)
    copy = store.create(engine, {"n": 1}, "h", starts_total=2, cached=hit)
    assert copy.status == "succeeded" and copy.cached_from == job.id
    assert copy.result == {"status": "optimal"} and copy.starts_done == 2


def test_progress_is_recorded_for_the_running_attempt_only(tmp_path):
    engine = _engine(tmp_path)
    store.create(engine, {"n": 1}, "a", starts_total=4)
    job = store.claim_next(engine)
    assert store.set_progress(engine, job, 2)
    assert store.get(engine, job.id).starts_done == 2
    store.requeue_running(engine, max_attempts=3)  # the service restarted: not ours any more
    assert not store.set_progress(engine, job, 3)


def test_only_a_job_whose_worker_went_silent_is_requeued(tmp_path):
    engine = _engine(tmp_path)
    job = store.create(engine, {"n": 1}, "a")
    claimed = store.claim_next(engine)
    assert store.requeue_running(engine, 3, silent_for_s=30.0)["requeued"] == 0  # alive
    assert store.heartbeat(engine, claimed)
    assert store.requeue_running(engine, 3, silent_for_s=0.0)["requeued"] == 1
    assert store.get(engine, job.id).status == "queued"
    assert not store.heartbeat(engine, claimed)  # no longer its job


def test_a_store_of_an_earlier_version_gains_the_new_columns(tmp_path):
    import sqlite3

    path = tmp_path / "old.db"
    with sqlite3.connect(path) as db:  # the jobs table before heartbeat_at existed
        columns = [c for c in store.jobs.columns if c.name != "heartbeat_at"]
        spec = ", ".join(f"{c.name} {c.type.compile()}" for c in columns)
        db.execute(f"CREATE TABLE jobs ({spec})")
        db.execute(
            "INSERT INTO jobs (seq, id, kind, status, request, request_sha256, attempts, "
            "cancel_requested, starts_total, starts_done, created_at) "
            "VALUES (1, 'j1', 'optimize', 'running', '{}', 'h', 1, 0, 1, 0, 'x')"
        )
    engine = store.connect(f"sqlite:///{path}")
    assert store.get(engine, "j1").heartbeat_at is None
    assert store.requeue_running(engine, 3, silent_for_s=30.0)["requeued"] == 1  # never beat


def test_reads_and_the_cache_are_per_owner(tmp_path):
    engine = _engine(tmp_path)
    mine = store.create(engine, {"n": 1}, "h", owner="alice")
    theirs = store.create(engine, {"n": 1}, "h", owner="bob")
    assert store.get(engine, mine.id, "alice").owner == "alice"
    assert store.get(engine, mine.id, "bob") is None and store.get(engine, mine.id) is not None
    assert [j.id for j in store.list_jobs(engine, 10, 0, owner="bob")[0]] == [theirs.id]
    assert store.list_jobs(engine, 10, 0)[1] == 2  # None: everyone's
    assert store.cancel(engine, mine.id, "bob") is None
    assert store.get(engine, mine.id).status == "queued"  # bob cannot cancel alice's job
    store.finish(engine, store.claim_next(engine), {"status": "optimal"})  # alice's
    assert store.find_succeeded(engine, "h", "optimize", "alice").id == mine.id
    assert store.find_succeeded(engine, "h", "optimize", "bob") is None


def test_a_store_before_owners_gains_the_owner_column_its_jobs_anonymous(tmp_path):
    import sqlite3

    path = tmp_path / "old.db"
    with sqlite3.connect(path) as db:  # the jobs table of the version before owners
        columns = [c for c in store.jobs.columns if c.name != "owner"]
        spec = ", ".join(f"{c.name} {c.type.compile()}" for c in columns)
        db.execute(f"CREATE TABLE jobs ({spec})")
        db.execute(
            "INSERT INTO jobs (seq, id, kind, status, request, request_sha256, attempts, "
            "cancel_requested, starts_total, starts_done, created_at) "
            "VALUES (1, 'j1', 'optimize', 'queued', '{}', 'h', 0, 0, 1, 0, 'x')"
        )
    engine = store.connect(f"sqlite:///{path}")
    assert store.get(engine, "j1").owner == store.ANONYMOUS
    assert store.get(engine, "j1", "alice") is None
    assert store.create(engine, {}, "h2", owner="alice").owner == "alice"
    indexes = {i["name"] for i in store.inspect(engine).get_indexes("jobs")}
    assert "ix_jobs_owner" in indexes
    engine.dispose()
    assert store.get(store.connect(f"sqlite:///{path}"), "j1").owner == store.ANONYMOUS  # again


def test_a_job_past_its_time_limit_is_timed_out_by_its_own_attempt_only(tmp_path):
    engine = _engine(tmp_path)
    job = store.create(engine, {"n": 1}, "a")
    assert not store.time_out(engine, job, "late")  # queued: not ours to time out
    stale = store.claim_next(engine)
    store.requeue_running(engine, max_attempts=3)
    fresh = store.claim_next(engine)
    assert not store.time_out(engine, stale, "late")
    assert store.time_out(engine, fresh, "time limit of 1 s reached", {"partial": True})
    done = store.get(engine, job.id)
    assert (done.status, done.error, done.result) == (
        "timed_out",
        "time limit of 1 s reached",
        {"partial": True},
    )
    assert done.status in store.FINISHED
    assert store.find_succeeded(engine, "a", "optimize", store.ANONYMOUS) is None
    assert store.cancel(engine, job.id).status == "timed_out"  # finished: unchanged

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


def _raw(engine, job_id, column):
    with engine.connect() as conn:
        return conn.execute(
            store.select(store.jobs.c[column]).where(store.jobs.c.id == job_id)
        ).scalar_one()


def test_owners_take_turns_in_the_queue(tmp_path):
    engine = _engine(tmp_path)
    for n in range(5):
        store.create(engine, {"n": n}, f"a{n}", owner="A")
    store.create(engine, {"n": 9}, "b", owner="B")
    first, second = store.claim_next(engine), store.claim_next(engine)  # two workers
    assert (first.owner, second.owner) == ("A", "B")  # B's job second, not sixth
    engine = _engine(tmp_path / "one-worker")
    for n in range(3):
        store.create(engine, {"n": n}, f"a{n}", owner="A")
    store.create(engine, {"n": 9}, "b", owner="B")
    owners = []
    while (job := store.claim_next(engine)) is not None:  # each finished before the next
        owners.append(job.owner)
        store.finish(engine, job, {"status": "optimal"})
    assert owners == ["A", "B", "A", "A"]


def test_an_owner_over_its_queue_limit_is_refused_a_cached_request_too(tmp_path):
    engine = _engine(tmp_path)
    store.create(engine, {"n": 0}, "h", owner="A")
    store.finish(engine, store.claim_next(engine), {"status": "optimal"})
    hit = store.find_succeeded(engine, "h", "optimize", "A")
    for n in (1, 2):
        store.create(engine, {"n": n}, f"a{n}", owner="A", max_queued_per_owner=2)
    for cached in (None, hit):
        try:
            store.create(engine, {"n": 0}, "h", owner="A", max_queued_per_owner=2, cached=cached)
        except store.QueueFull as exc:
            assert (exc.queued, exc.limit, exc.per_owner) == (2, 2, True)
        else:
            raise AssertionError("not refused")
    assert store.create(engine, {"n": 3}, "b", owner="B", max_queued_per_owner=2).owner == "B"


def test_a_cached_job_refers_to_the_result_and_outlives_its_source(tmp_path):
    engine = _engine(tmp_path)
    source = store.create(engine, {"n": 1}, "h")
    store.finish(engine, store.claim_next(engine), {"status": "optimal"})
    hit = store.find_succeeded(engine, "h", "optimize", store.ANONYMOUS)
    assert hit.result is None and hit.request is None  # a summary only
    refs = [store.create(engine, {"n": 1}, "h", cached=hit) for _ in range(2)]
    store.create(engine, {"n": 1}, "h")
    store.finish_cached(engine, store.claim_next(engine), hit)  # the worker's cache path
    later = store.find_succeeded(engine, "h", "optimize", store.ANONYMOUS)
    refs.append(store.get(engine, store.list_jobs(engine, 1, 0)[0][0].id))
    for ref in refs:
        assert _raw(engine, ref.id, "result") is None  # no copy
        assert store.get(engine, ref.id).result == {"status": "optimal"}
        assert ref.cached_from == source.id and later.id == source.id
    assert store.delete(engine, source.id).id == source.id  # its result goes to the oldest
    assert store.get(engine, source.id) is None
    assert _raw(engine, refs[0].id, "result") is not None
    assert {_raw(engine, r.id, "result_of") for r in refs[1:]} == {refs[0].id}
    for ref in refs:
        assert store.get(engine, ref.id).result == {"status": "optimal"}
    assert store.find_succeeded(engine, "h", "optimize", store.ANONYMOUS).id == refs[0].id


def test_listings_select_neither_results_nor_requests(tmp_path):
    engine = _engine(tmp_path)
    store.create(engine, {"n": 1}, "h")
    store.finish(engine, store.claim_next(engine), {"status": "optimal"})
    statements = []
    store.event.listen(engine, "before_cursor_execute", lambda *a: statements.append(a[2]))
    items, total = store.list_jobs(engine, 10, 0)
    store.find_succeeded(engine, "h", "optimize", store.ANONYMOUS)
    assert total == 1 and items[0].result is None and items[0].request is None
    assert len(statements) == 3
    for statement in statements:
        columns = statement.split(" FROM ")[0].removeprefix("SELECT ").replace(",", " ").split()
        assert not {"jobs.result", "jobs.request"} & set(columns), statement


def test_the_cache_is_keyed_by_the_code_version(tmp_path):
    engine = _engine(tmp_path)
    store.create(engine, {"n": 1}, "h", version="src-old")
    store.finish(engine, store.claim_next(engine), {"status": "optimal"})
    assert store.find_succeeded(engine, "h", "optimize", store.ANONYMOUS, "src-new") is None
    assert store.find_succeeded(engine, "h", "optimize", store.ANONYMOUS, "src-old") is not None
    assert store.find_succeeded(engine, "h", "optimize", store.ANONYMOUS) is None  # no version


def test_purge_deletes_expired_finished_jobs_a_bounded_batch_at_a_time(tmp_path):
    engine = _engine(tmp_path)
    old = [store.create(engine, {"n": n}, f"o{n}") for n in range(3)]
    for _ in old:
        store.finish(engine, store.claim_next(engine), {"status": "optimal"})
    simulation = store.record(engine, "simulate", {}, "s", {"r": 1})
    queued = store.create(engine, {"n": 9}, "q")
    with engine.begin() as conn:  # all finished long ago
        conn.execute(store.jobs.update().values(finished_at="2000-01-01T00:00:00.000Z"))
    jobs_before, simulations_before = store.now(-30 * 86400), store.now(-86400)
    assert store.purge(engine, jobs_before, "1999", limit=2) == 2  # the simulation is younger
    assert store.purge(engine, jobs_before, "1999", limit=2) == 1
    assert store.get(engine, simulation) is not None
    assert store.purge(engine, jobs_before, simulations_before, limit=2) == 1
    assert store.list_jobs(engine, 10, 0)[0] == [store.get_summary(engine, queued.id)]


def test_the_size_of_the_database(tmp_path):
    engine = _engine(tmp_path)
    before = store.size_bytes(engine)
    store.record(engine, "simulate", {}, "s", {"big": "x" * 1_000_000})
    assert 0 < before < store.size_bytes(engine)

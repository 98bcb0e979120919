"""The job store: atomic claims, restart re-queueing with an attempt limit, the cache;
every test on SQLite and on PostgreSQL."""

from __future__ import annotations

import threading
from concurrent.futures import ThreadPoolExecutor

import pytest
from sqlalchemy import Column, MetaData, Table, create_engine, text

from service import store


@pytest.fixture
def new_engine(new_store_url):
    """A factory of engines on fresh stores (a SQLite file's folder is created)."""
    engines = []

    def make():
        engines.append(store.connect(new_store_url()))
        return engines[-1]

    yield make
    for engine in engines:
        engine.dispose()


@pytest.fixture
def engine(new_engine):
    return new_engine()


def test_claim_takes_the_oldest_queued_job_once(engine):
    first = store.create(engine, {"n": 1}, "a")
    second = store.create(engine, {"n": 2}, "b")
    claimed = store.claim_next(engine)
    assert claimed.id == first.id and claimed.status == "running" and claimed.attempts == 1
    assert store.claim_next(engine).id == second.id
    assert store.claim_next(engine) is None


def test_jobs_left_running_are_requeued_then_failed_after_three_attempts(engine):
    job = store.create(engine, {"n": 1}, "a")
    for attempt in (1, 2):
        assert store.claim_next(engine).attempts == attempt  # then the service dies
        assert store.requeue_running(engine, max_attempts=3)["requeued"] == 1
        assert store.get(engine, job.id).status == "queued"
    store.claim_next(engine)
    assert store.requeue_running(engine, max_attempts=3)["failed"] == 1
    failed = store.get(engine, job.id)
    assert failed.status == "failed" and "interrupted 3 times" in failed.error


def test_a_stale_worker_cannot_write_over_a_new_attempt(engine):
    store.create(engine, {"n": 1}, "a")
    stale = store.claim_next(engine)
    store.requeue_running(engine, max_attempts=3)
    fresh = store.claim_next(engine)
    assert not store.finish(engine, stale, {"old": True})
    assert store.finish(engine, fresh, {"new": True})
    assert store.get(engine, fresh.id).result == {"new": True}


def test_cancel_of_a_running_job_is_a_request_the_restart_honours(engine):
    job = store.create(engine, {"n": 1}, "a")
    store.claim_next(engine)
    assert store.cancel(engine, job.id).status == "running"
    assert store.cancel_requested(engine, job.id)
    assert store.requeue_running(engine, max_attempts=3)["cancelled"] == 1
    assert store.get(engine, job.id).status == "cancelled"


def test_cached_job_is_born_succeeded(engine):
    job = store.create(engine, {"n": 1}, "h", starts_total=2)
    store.finish(engine, store.claim_next(engine), {"status": "optimal"})
    hit = store.find_succeeded(engine, "h", "optimize", store.ANONYMOUS)
    copy = store.create(engine, {"n": 1}, "h", starts_total=2, cached=hit)
    assert copy.status == "succeeded" and copy.cached_from == job.id
    assert copy.result is None and copy.starts_done == 2  # a summary: the result is the source's
    assert store.get(engine, copy.id).result == {"status": "optimal"}


def test_progress_is_recorded_for_the_running_attempt_only(engine):
    store.create(engine, {"n": 1}, "a", starts_total=4)
    job = store.claim_next(engine)
    assert store.set_progress(engine, job, 2)
    assert store.get(engine, job.id).starts_done == 2
    store.requeue_running(engine, max_attempts=3)  # the service restarted: not ours any more
    assert not store.set_progress(engine, job, 3)


def test_only_a_job_whose_worker_went_silent_is_requeued(engine):
    job = store.create(engine, {"n": 1}, "a")
    claimed = store.claim_next(engine)
    assert store.requeue_running(engine, 3, silent_for_s=30.0)["requeued"] == 0  # alive
    assert store.heartbeat(engine, claimed)
    assert store.requeue_running(engine, 3, silent_for_s=0.0)["requeued"] == 1
    assert store.get(engine, job.id).status == "queued"
    assert not store.heartbeat(engine, claimed)  # no longer its job


def _earlier_store(url: str, without: str, status: str) -> None:
    """A jobs table of an earlier version (every column but ``without``) with one job."""
    columns = [
        Column(c.name, c.type, primary_key=c.primary_key)
        for c in store.jobs.columns
        if c.name != without
    ]
    engine = create_engine(url)
    old = Table("jobs", MetaData(), *columns)
    old.create(engine)
    with engine.begin() as conn:
        conn.execute(
            old.insert().values(
                id="j1", kind="optimize", status=status, request="{}",
                request_sha256="h", attempts=1, cancel_requested=False, starts_total=1,
                starts_done=0, created_at="x",
            )
        )  # fmt: skip
    engine.dispose()


def test_a_store_of_an_earlier_version_gains_the_new_columns(new_store_url):
    url = new_store_url()
    store.connect(url).dispose()  # the folder of a SQLite file
    with create_engine(url).begin() as conn:
        conn.execute(text("DROP TABLE jobs"))
    _earlier_store(url, without="heartbeat_at", status="running")
    engine = store.connect(url)
    assert store.get(engine, "j1").heartbeat_at is None
    assert store.requeue_running(engine, 3, silent_for_s=30.0)["requeued"] == 1  # never beat
    engine.dispose()


def test_reads_and_the_cache_are_per_owner(engine):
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


def test_a_store_before_owners_gains_the_owner_column_its_jobs_anonymous(new_store_url):
    url = new_store_url()
    store.connect(url).dispose()
    with create_engine(url).begin() as conn:
        conn.execute(text("DROP TABLE jobs"))
    _earlier_store(url, without="owner", status="queued")
    engine = store.connect(url)
    assert store.get(engine, "j1").owner == store.ANONYMOUS
    assert store.get(engine, "j1", "alice") is None
    assert store.create(engine, {}, "h2", owner="alice").owner == "alice"
    indexes = {i["name"] for i in store.inspect(engine).get_indexes("jobs")}
    assert "ix_jobs_owner" in indexes
    engine.dispose()
    engine = store.connect(url)
    assert store.get(engine, "j1").owner == store.ANONYMOUS  # again
    engine.dispose()


def test_a_job_past_its_time_limit_is_timed_out_by_its_own_attempt_only(engine):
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


def test_owners_take_turns_in_the_queue(engine, new_engine):
    for n in range(5):
        store.create(engine, {"n": n}, f"a{n}", owner="A")
    store.create(engine, {"n": 9}, "b", owner="B")
    first, second = store.claim_next(engine), store.claim_next(engine)  # two workers
    assert (first.owner, second.owner) == ("A", "B")  # B's job second, not sixth
    engine = new_engine()  # one worker
    for n in range(3):
        store.create(engine, {"n": n}, f"a{n}", owner="A")
    store.create(engine, {"n": 9}, "b", owner="B")
    owners = []
    while (job := store.claim_next(engine)) is not None:  # each finished before the next
        owners.append(job.owner)
        store.finish(engine, job, {"status": "optimal"})
    assert owners == ["A", "B", "A", "A"]


def test_an_owner_over_its_queue_limit_is_refused_a_cached_request_too(engine):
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


def test_a_cached_job_refers_to_the_result_and_outlives_its_source(engine):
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


def test_listings_select_neither_results_nor_requests(engine):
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


def test_the_cache_is_keyed_by_the_code_version(engine):
    store.create(engine, {"n": 1}, "h", version="src-old")
    store.finish(engine, store.claim_next(engine), {"status": "optimal"})
    assert store.find_succeeded(engine, "h", "optimize", store.ANONYMOUS, "src-new") is None
    assert store.find_succeeded(engine, "h", "optimize", store.ANONYMOUS, "src-old") is not None
    assert store.find_succeeded(engine, "h", "optimize", store.ANONYMOUS) is None  # no version


def test_a_result_is_filed_under_the_version_of_the_worker_that_computed_it(engine):
    store.create(engine, {"n": 1}, "h", version="src-old")  # submitted to an old service
    job = store.claim_next(engine, version="src-new")  # run by a worker of the new code
    assert job.version == "src-new"
    store.finish(engine, job, {"status": "optimal"})
    assert store.find_succeeded(engine, "h", "optimize", store.ANONYMOUS, "src-old") is None
    assert store.find_succeeded(engine, "h", "optimize", store.ANONYMOUS, "src-new").id == job.id


def test_purge_deletes_expired_finished_jobs_a_bounded_batch_at_a_time(engine):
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


def test_the_size_of_the_database(engine):
    before = store.size_bytes(engine)
    store.record(engine, "simulate", {}, "s", {"big": "x" * 1_000_000})
    assert 0 < before < store.size_bytes(engine)


def _together(threads: int, work) -> list:
    """``work(n)`` in ``threads`` threads started at once; their returns."""
    barrier = threading.Barrier(threads)

    def run(n):
        barrier.wait()
        return work(n)

    with ThreadPoolExecutor(threads) as pool:
        return list(pool.map(run, range(threads)))


def test_concurrent_claims_take_each_job_once(engine):
    for n in range(40):
        store.create(engine, {"n": n}, f"h{n}", owner=f"owner-{n % 3}")

    def claim_all(_n):
        claimed = []
        while (job := store.claim_next(engine)) is not None:
            claimed.append(job.id)
        return claimed

    claims = [job_id for claimed in _together(8, claim_all) for job_id in claimed]
    assert len(claims) == len(set(claims)) == 40  # none twice, none left


def test_concurrent_submissions_keep_the_queue_limits(engine):
    def submit(n):
        try:
            return store.create(engine, {"n": n}, f"h{n}", owner="A", max_queued_per_owner=3)
        except store.QueueFull:
            return None

    accepted = [job for job in _together(8, submit) if job is not None]
    assert len(accepted) == 3 == store.list_jobs(engine, 10, 0, status="queued")[1]

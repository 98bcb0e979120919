"""Tenants: tokens name clients; a client sees, reports and cancels its own jobs only (404
as for no job at all), an admin everyone's; the result cache is per client."""

from __future__ import annotations

from model.examples import short_case
from service import store
from service.tokens import token_hash
from tests.service.examples import tiny_sweep

TOKENS = ("alice:alice-token", "bob:bob-token", "root:root-token:admin")
ALICE, BOB, ROOT = ({"Authorization": f"Bearer {name}-token"} for name in ("alice", "bob", "root"))
NO_JOB = "0" * 32


def _submit(client, headers: dict, rpm: float = 50.0) -> dict:
    response = client.post("/v1/sweeps", json=tiny_sweep(rpm), headers=headers)
    assert response.status_code == 202, response.text
    return response.json()


def _not_found(response, job_id: str, missing) -> None:
    """A 404 the same as for a job that does not exist (its id aside)."""
    assert response.status_code == 404
    assert response.json() == {
        "detail": [{**missing.json()["detail"][0], "msg": f"no job {job_id!r}"}]
    }


def test_a_client_sees_reports_and_cancels_only_its_own_jobs(make_client):
    client = make_client(api_tokens=TOKENS)
    mine, theirs = _submit(client, ALICE, 50.0), _submit(client, BOB, 60.0)
    assert (mine["owner"], theirs["owner"]) == ("alice", "bob")
    for me, own, other in ((ALICE, mine, theirs), (BOB, theirs, mine)):
        page = client.get("/v1/jobs", headers=me).json()
        assert [j["id"] for j in page["items"]] == [own["id"]] and page["total"] == 1
        assert client.get(f"/v1/jobs/{own['id']}", headers=me).status_code == 200
        assert client.get(f"/v1/jobs/{own['id']}/report", headers=me).status_code == 409
        missing = client.get(f"/v1/jobs/{NO_JOB}", headers=me)
        for method, path in (
            ("GET", f"/v1/jobs/{other['id']}"),
            ("GET", f"/v1/jobs/{other['id']}/report"),
            ("DELETE", f"/v1/jobs/{other['id']}"),
        ):
            _not_found(client.request(method, path, headers=me), other["id"], missing)
    assert client.get(f"/v1/jobs/{mine['id']}", headers=ALICE).json()["status"] == "queued"

    page = client.get("/v1/jobs", headers=ROOT).json()  # the admin sees both
    assert page["total"] == 2 and {j["owner"] for j in page["items"]} == {"alice", "bob"}
    assert client.get(f"/v1/jobs/{theirs['id']}", headers=ROOT).status_code == 200
    assert client.delete(f"/v1/jobs/{theirs['id']}", headers=ROOT).json()["status"] == "cancelled"
    assert client.get(f"/v1/jobs/{theirs['id']}", headers=BOB).json()["status"] == "cancelled"
    assert client.get("/v1/jobs", headers=ROOT).json()["total"] == 2  # root submitted none


def test_the_result_cache_is_per_client(make_client, tiny_sweep_result):
    client = make_client(api_tokens=TOKENS)
    engine = client.app.state.engine
    first = _submit(client, ALICE)
    assert store.finish(engine, store.claim_next(engine), tiny_sweep_result)
    again = _submit(client, ALICE)  # the same request of the same client: the cache
    assert again["status"] == "succeeded" and again["cached_from"] == first["id"]
    assert again["owner"] == "alice" and "result" not in again  # a reference: its Location
    assert client.get(f"/v1/jobs/{again['id']}", headers=ALICE).json()["result"] is not None
    for headers in (BOB, ROOT):  # the same request of others: jobs of their own, queued
        theirs = _submit(client, headers)
        assert theirs["status"] == "queued" and theirs["cached_from"] is None
        assert theirs["request_sha256"] == first["request_sha256"]
    # the worker's look at the cache when it claims bob's job finds nothing of bob's
    assert store.find_succeeded(engine, first["request_sha256"], "sweep", "bob") is None


def test_simulations_are_kept_for_their_client(make_client):
    client = make_client(api_tokens=TOKENS)
    response = client.post("/v1/simulate", json=short_case(1.0), headers=BOB)
    assert response.status_code == 200, response.text
    kept = response.headers["content-location"]
    assert client.get(kept, headers=BOB).json()["owner"] == "bob"
    assert client.get(kept, headers=ALICE).status_code == 404
    assert client.get(f"{kept}/report", headers=BOB).status_code == 200


def test_a_tokens_file_and_plain_tokens(make_client, tmp_path):
    path = tmp_path / "tokens"
    path.write_text("# the drilling team\ncarol:carol-token\n\n  # admins\ndave:dave-token:admin\n")
    client = make_client(api_tokens=("plain-token",), api_tokens_file=str(path))
    carol, dave = ({"Authorization": f"Bearer {n}-token"} for n in ("carol", "dave"))
    plain = {"Authorization": "Bearer plain-token"}
    job = _submit(client, carol)
    assert job["owner"] == "carol"
    anonymous_named = _submit(client, plain)["owner"]
    assert anonymous_named == f"token-{token_hash('plain-token')[:12]}"
    assert client.get("/v1/jobs", headers=plain).json()["total"] == 1
    assert client.get("/v1/jobs", headers=dave).json()["total"] == 2
    assert client.get(f"/v1/jobs/{job['id']}", headers=plain).status_code == 404
    assert client.get("/v1/jobs", headers={"Authorization": "Bearer carol"}).status_code == 401


def test_without_tokens_everything_is_anonymous_and_visible(make_client, tmp_path):
    engine = store.connect(f"sqlite:///{tmp_path}/jobs.db")
    named = store.create(engine, {}, "h", kind="sweep", owner="alice")  # of a tokens era
    engine.dispose()
    client = make_client()
    job = _submit(client, {})
    assert job["owner"] == store.ANONYMOUS
    assert client.get("/v1/jobs").json()["total"] == 2
    assert client.get(f"/v1/jobs/{named.id}").json()["owner"] == "alice"


def test_an_admin_lists_one_client_s_jobs_and_a_client_only_its_own(make_client):
    client = make_client(api_tokens=TOKENS)
    mine, theirs = _submit(client, ALICE, 50.0), _submit(client, BOB, 60.0)
    page = client.get("/v1/jobs?owner=bob", headers=ROOT).json()
    assert [j["id"] for j in page["items"]] == [theirs["id"]]
    own = client.get("/v1/jobs?owner=alice", headers=ALICE).json()
    assert [j["id"] for j in own["items"]] == [mine["id"]]
    refused = client.get("/v1/jobs?owner=bob", headers=ALICE)
    assert refused.status_code == 403 and refused.json()["detail"][0]["loc"] == ["query", "owner"]


def test_a_shared_cache_answers_one_client_with_another_s_result(make_client, tiny_sweep_result):
    """BHA_SHARE_CACHE: a team that shares designs; off (the default), see above."""
    client = make_client(api_tokens=TOKENS, share_cache=True)
    first = _submit(client, ALICE)
    engine = client.app.state.engine
    store.finish(engine, store.claim_next(engine), tiny_sweep_result)
    again = _submit(client, BOB)
    assert again["owner"] == "bob" and again["status"] == "succeeded"
    assert again["cached_from"] == first["id"]
    result = client.get(f"/v1/jobs/{again['id']}", headers=BOB).json()["result"]
    assert result["kind"] == "sweep"

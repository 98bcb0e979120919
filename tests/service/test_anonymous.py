"""Anonymous mode (no tokens): loopback peers only, a loopback Host only (DNS rebinding),
and bodies of the route's media type only (with tokens too: no POST from a web page without a
preflight)."""

from __future__ import annotations

import ipaddress
import json
import socket
import urllib.error
import urllib.request

import pytest

from model.examples import short_case
from optimizer.examples import optimize_request
from service.auth import loopback_name
from service.local import Server

SIMPLE_TYPES = ("text/plain", "text/plain; charset=utf-8", "application/x-www-form-urlencoded")


def _loc_and_type(response) -> tuple[list, str]:
    item = response.json()["detail"][0]
    return item["loc"], item["type"]


BODIES = (
    ("/v1/simulate", short_case(1.0)),
    ("/v1/modes", short_case(1.0)),
    ("/v1/optimize", optimize_request()),
    ("/v1/sweeps", {"case": short_case(1.0), "grid": {"rotary_speed_rpm": [50]}}),
    ("/v1/cases/import", {"tubular": "<x/>", "well": {}}),
)


@pytest.mark.parametrize("tokens", [False, True])
@pytest.mark.parametrize("content_type", [*SIMPLE_TYPES, None])
def test_a_body_that_is_not_json_is_refused(make_client, content_type, tokens):
    """415 with tokens or without (with them, after the token is checked: 401 first)."""
    client = make_client(api_tokens=("t",) if tokens else ())
    authorization = {"Authorization": "Bearer t"} if tokens else {}
    headers = {} if content_type is None else {"Content-Type": content_type}
    for path, body in BODIES:
        response = client.post(path, content=json.dumps(body), headers=headers | authorization)
        assert response.status_code == 415, (path, response.text)
        assert _loc_and_type(response) == (["header", "Content-Type"], "unsupported_media_type")
        if tokens:
            assert client.post(path, content=json.dumps(body), headers=headers).status_code == 401
    assert client.get("/v1/jobs", headers=authorization).json()["total"] == 0  # nothing queued


def test_the_import_takes_xml_and_json(client):
    for content_type in ("application/xml", "text/xml", "application/json"):
        response = client.post(
            "/v1/cases/import", content=b"<nope", headers={"Content-Type": content_type}
        )
        assert response.status_code == 422, (content_type, response.text)  # read, then refused


@pytest.mark.parametrize(
    ("host", "status"),
    [
        ("127.0.0.1:8000", 200),
        ("127.0.0.1", 200),
        ("localhost:8000", 200),
        ("LOCALHOST", 200),
        ("[::1]:8000", 200),
        ("evil.example:8000", 421),
        ("evil.example", 421),
        ("127.0.0.1.evil.example", 421),
        ("localhost:80:80", 421),
        ("[::1", 421),
        ("10.1.2.3:8000", 421),
        ("", 421),
    ],
)
def test_the_host_must_be_a_loopback_name(client, host, status):
    for path in ("/v1/jobs", "/healthz"):
        response = client.get(path, headers={"Host": host})
        assert response.status_code == status, (host, response.text)
    if status == 421:
        assert _loc_and_type(response) == (["header", "Host"], "misdirected_host")


def test_a_peer_beyond_loopback_is_refused_without_tokens(make_client):
    for path in ("/v1/jobs", "/healthz", "/openapi.json"):
        response = make_client(peer="192.0.2.7").get(path)
        assert response.status_code == 403, response.text
        assert _loc_and_type(response) == (["client"], "not_loopback")
    assert make_client(peer="::1").get("/v1/jobs").status_code == 200
    assert make_client(peer="192.0.2.7", allow_anonymous=True).get("/v1/jobs").status_code == 200
    with_tokens = make_client(peer="192.0.2.7", api_tokens=("t",))
    assert with_tokens.get("/v1/jobs").status_code == 401  # tokens decide, from anywhere
    assert with_tokens.get("/v1/jobs", headers={"Authorization": "Bearer t"}).status_code == 200


def test_loopback_names():
    for name in ("127.0.0.1", "127.8.9.10", "::1", "::ffff:127.0.0.1", "localhost"):
        assert loopback_name(name), name
    for name in ("0.0.0.0", "192.0.2.7", "::", "::ffff:192.0.2.7", "localhost.evil", ""):
        assert not loopback_name(name), name


def _own_address() -> str | None:
    """This machine's address on its default route (no packet is sent), if not loopback."""
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as probe:
        try:
            probe.connect(("192.0.2.1", 9))
        except OSError:
            return None
        address = probe.getsockname()[0]
    return None if ipaddress.ip_address(address).is_loopback else address


def test_uvicorn_on_all_addresses_without_tokens_answers_loopback_only(tmp_path):
    """`uvicorn service.app:app --host 0.0.0.0`, which bypasses `bha serve`'s check."""
    address = _own_address()
    if address is None:
        pytest.skip("no address beyond loopback on this machine")
    server = Server(
        tmp_path / "bha.db",
        tmp_path / "server.log",
        host="0.0.0.0",
        BHA_WORKERS="0",
        BHA_ANALYSIS_PROCESSES="1",
    )
    try:
        assert server.call("GET", "/v1/jobs")[0] == 200  # from loopback
        request = urllib.request.Request(f"http://{address}:{server.port}/v1/jobs")
        with pytest.raises(urllib.error.HTTPError) as refused:
            urllib.request.urlopen(request, timeout=30)
        assert refused.value.code == 403
        assert json.loads(refused.value.read())["detail"][0]["loc"] == ["client"]
    finally:
        server.stop()


@pytest.mark.parametrize(
    ("tokens", "peer"), [((), "127.0.0.1"), (("t",), "192.0.2.7")], ids=["anonymous", "tokens"]
)
def test_allowed_hosts_are_answered_and_no_other(make_client, tokens, peer):
    """BHA_ALLOWED_HOSTS: the listed names and loopback are answered, any other Host 421 (a
    DNS name rebound to the service), with tokens too."""
    client = make_client(peer=peer, api_tokens=tokens, allowed_hosts="bha.example, BHA2.example")
    auth = {"Authorization": "Bearer t"} if tokens else {}
    for host, status in (
        ("bha.example:8000", 200),
        ("bha2.example", 200),
        ("127.0.0.1:8000", 200),
        ("evil.example", 421),
        ("bha.example.evil", 421),
    ):
        response = client.get("/v1/jobs", headers={"Host": host, **auth})
        assert response.status_code == status, (host, response.text)
        if status == 421:
            assert _loc_and_type(response) == (["header", "Host"], "misdirected_host")

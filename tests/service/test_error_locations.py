"""Error locations travel as data, pydantic's loc tuples, from where a problem is found to
the 422 body: a key that reads like a path ('string[3].x') or holds ': ' comes back as
the one key it is, and the CLI still says it in one line with exit code 2."""

from __future__ import annotations

import copy
import json

import pytest

from model.examples import short_case
from optimizer.examples import optimize_request
from service.cli import EXIT_INPUT, main

ODD_KEYS = ("string[3].x", "a: b", "x.y", "0", "")


def _items(response) -> list[dict]:
    assert response.status_code == 422, response.text
    return response.json()["detail"]


def _with(doc: dict, where: list, key: str) -> dict:
    """``doc`` with an unknown field ``key`` added to the object at path ``where``."""
    doc = copy.deepcopy(doc)
    target = doc
    for part in where:
        target = target[part]
    target[key] = 1.0
    return doc


@pytest.mark.parametrize("key", ODD_KEYS)
def test_an_unknown_key_comes_back_as_the_one_key_it_is(client, key):
    case = short_case(1.0)
    for path, doc, where in (
        ("/v1/modes", case, []),
        ("/v1/modes", case, ["wellbore"]),
        ("/v1/modes", case, ["string", 3]),  # inside the union of component kinds
        ("/v1/optimize", optimize_request(), ["case", "string", 3]),
        ("/v1/sweeps", {"case": case, "grid": {"rotary_speed_rpm": [50.0]}}, ["case"]),
    ):
        (item,) = _items(client.post(path, json=_with(doc, where, key)))
        assert item["loc"] == ["body", *where, key], (path, item)
        assert item["type"] == "extra_forbidden" and item["msg"].startswith("unknown field")


def test_a_problem_the_model_finds_keeps_its_field_across_the_analysis_process(client):
    case = short_case(1.0)
    case["operation"]["weight_on_bit_n"] = 5e6  # valid input that buckles the BHA
    (item,) = _items(client.post("/v1/modes", json=case))
    assert item["loc"] == ["body", "operation", "weight_on_bit_n"]
    assert item["type"] == "buckling" and item["msg"].startswith("5000.0 kN buckles the BHA")
    request = optimize_request()
    request["case"]["operation"]["weight_on_bit_n"] = 5e6
    (item,) = _items(client.post("/v1/optimize", json=request))
    assert item["loc"] == ["body", "case", "operation", "weight_on_bit_n"]
    assert item["type"] == "buckling"


def test_every_issue_is_an_item_at_its_field(client):
    case = short_case(1.0)
    for n in (1, 2):
        case["string"][n]["a: b"] = 1.0
        case["string"][n]["length_m"] = -1.0
    locs = [item["loc"] for item in _items(client.post("/v1/modes", json=case))]
    assert sorted(locs, key=json.dumps) == sorted(
        ([["body", "string", n, f] for n in (1, 2) for f in ("a: b", "length_m")]), key=json.dumps
    )


def test_the_cli_says_an_odd_key_in_one_line_with_exit_code_2(tmp_path, capsys, monkeypatch):
    from model import build

    # main() sets this process's compile options: put them back after the test.
    monkeypatch.setattr(build._BUILT, "compile_options", build._BUILT.compile_options)
    path = tmp_path / "case.json"
    path.write_text(json.dumps(_with(short_case(1.0), ["wellbore"], "a: b")))
    assert main(["modes", str(path)]) == EXIT_INPUT
    err = capsys.readouterr().err
    assert err == f'bha: {path}: wellbore["a: b"]: unknown field\n'

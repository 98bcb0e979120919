"""Which documents make a report: the two result kinds, and a one-line ReportError else."""

from __future__ import annotations

import copy
import re

import pytest

from tests.reports.documents import report_error, source


def test_the_two_kinds_are_told_apart(simulation, optimization):
    assert source(simulation).kind == "simulation"
    view = source(optimization)
    assert view.kind == "optimization"
    assert [r.label for r in view.runs] == ["baseline", "optimized"]


def _without(doc: dict, *path) -> dict:
    doc = copy.deepcopy(doc)
    inner = doc
    for key in path[:-1]:
        inner = inner[key]
    del inner[path[-1]]
    return doc


def _modes_result(simulation: dict) -> dict:
    keys = ("success", "status", "message", "case", "natural_frequencies_hz", "resonance")
    return {k: simulation[k] for k in keys} | {"kind": "modes", "critical_weight_on_bit_n": 1e5}


@pytest.mark.parametrize(
    "make, words",
    [
        (lambda s: [s], "JSON object, not list"),
        (lambda s: {}, "not a simulation, optimization, sweep or modes result: no kind"),
        (lambda s: {"name": "x", "string": []}, "not a simulation, optimization, sweep or modes"),
        (lambda s: {**s, "kind": "report"}, "kind 'report' is none of simulation, modes"),
        (lambda s: _without(_modes_result(s), "kind"), "modes result"),
        (_modes_result, "modes result"),
        (
            lambda s: _without(s, "input", "string"),
            "simulation result: input.string: required field is missing",
        ),
        (
            lambda s: _without(s, "resonance"),
            "simulation result: resonance: required field is missing",
        ),
        (lambda s: _without(s, "input", "wellbore", "hole_diameter_m"), "hole_diameter_m"),
        (
            lambda s: {**s, "natural_frequencies_hz": {"axial": 3}},
            "natural_frequencies_hz.axial: must be a valid list",
        ),
        (lambda s: {**s, "static": {**s["static"], "supports": 3}}, "static.supports: must be"),
        (
            lambda s: _without(s, "static", "hook_load_n"),
            "static.hook_load_n: required field is missing",
        ),
    ],
)
def test_anything_else_is_a_one_line_report_error(simulation, make, words):
    message = report_error(make(simulation))
    assert words in message and "\n" not in message


def test_a_broken_optimized_part_is_named(optimization):
    doc = copy.deepcopy(optimization)
    del doc["optimized"]["input"]["string"][2]["length_m"]
    pattern = r"optimization result: optimized\.input\.string\[2\]\.length_m: required field"
    assert re.match(pattern, report_error(doc))


def test_a_string_component_that_is_not_a_number(simulation):
    doc = copy.deepcopy(simulation)
    doc["input"]["string"][0]["outer_diameter_m"] = "twelve"
    assert re.search(r"input\.string\[0\]\.outer_diameter_m: ", report_error(doc))

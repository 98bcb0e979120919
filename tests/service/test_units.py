"""Results in field units over HTTP (documents/results/units.py): `?units=field` on simulate, modes
and a job, and `units` on an optimize or sweep request; each read back is the SI result."""

from __future__ import annotations

import pytest

from documents.results.documents import read_result
from model.examples import short_case
from optimizer.examples import optimize_request
from service import store
from tests.documents.results.documents import legacy_document
from tests.documents.test_quantities import _same

FOOT, INCH, LBF = 0.3048, 0.0254, 4.4482216152605


def _si_twin(field: dict) -> dict:
    """A field-units result read back (documents.results.documents.read_result) as JSON."""
    return read_result(field).to_dict()


def test_simulate_and_modes_in_field_units_read_back_to_the_si_answer(client):
    case = short_case(0.5)
    si = client.post("/v1/simulate", json=case).json()
    response = client.post("/v1/simulate?units=field", json=case)
    assert response.status_code == 200, response.text
    field = response.json()
    assert field["kind"] == "simulation" and field["units"] == "field" and si["units"] == "si"
    hole = field["input"]["wellbore"]["hole_diameter_m"]
    assert hole == {"value": pytest.approx(0.3112 / INCH), "unit": "in"}
    span = field["contact"][1]
    assert span["top_m"] == {"value": pytest.approx(si["contact"][1]["top_m"] / FOOT), "unit": "ft"}
    assert field["bit_force"]["weight_on_bit_n"]["value"] == pytest.approx(100e3 / LBF)
    assert field["natural_frequencies_hz"] == si["natural_frequencies_hz"]  # Hz stays Hz
    back = _si_twin(field)
    for doc in (back, si):
        doc.pop("stats")  # times of each run
    _same(si, back)
    modes = client.post("/v1/modes?units=field", json=case).json()
    assert modes["units"] == "field" and modes["static"]["hook_load_n"]["unit"] == "lbf"
    bad = client.post("/v1/modes?units=imperial", json=case)
    assert bad.status_code == 422 and bad.json()["detail"][0]["loc"] == ["query", "units"]


def test_a_job_shows_its_request_s_units_unless_asked(client):
    """An optimize request with units field: its job's result in field units, ?units=si
    the SI one; a simulate job (a case has no units) in SI unless asked."""
    engine = client.app.state.engine
    request = {**optimize_request(), "units": "field"}
    assert client.post("/v1/optimize", json=request).status_code == 202  # accepted as valid
    job_id = store.record(
        engine, "optimize", request, "f" * 64, legacy_document("67b7cac-optimization")
    )
    field = client.get(f"/v1/jobs/{job_id}").json()["result"]
    assert (
        field["units"] == "field" and field["design"]["shock_sub_stiffness_n_m"]["unit"] == "lbf/in"
    )
    si = client.get(f"/v1/jobs/{job_id}?units=si").json()["result"]
    assert si["units"] == "si" and isinstance(si["design"]["shock_sub_stiffness_n_m"], float)
    _same(si, _si_twin(field))
    report = client.get(f"/v1/jobs/{job_id}/report")
    assert report.status_code == 200 and "<svg" in report.text

    simulated = client.post("/v1/simulate", json=short_case(0.5))
    kept = simulated.headers["content-location"]
    assert client.get(kept).json()["result"]["units"] == "si"
    assert client.get(f"{kept}?units=field").json()["result"]["units"] == "field"


def test_a_sweep_request_takes_units_too(client):
    body = {"case": short_case(0.5), "grid": {"rotary_speed_rpm": [50]}, "units": "field"}
    assert client.post("/v1/sweeps", json=body).status_code == 202
    body["units"] = "metric"
    refused = client.post("/v1/sweeps", json=body)
    assert refused.status_code == 422 and refused.json()["detail"][0]["loc"] == ["body", "units"]

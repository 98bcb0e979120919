"""Multi-start IPOPT: statuses and results, on short simulations of the shared case."""

from __future__ import annotations

import json

import pytest

from optimizer.request import OptimizeRequest
from optimizer.solve import optimize
from tests.optimizer.requests import request, short_case
from tests.service.test_cli import bha


def vard_band_request(max_iterations: int, starts: int) -> dict:
    """VARD frequency held within 3 % of the first axial mode (1.44 Hz), margin 10 %."""
    return request(
        short_case(1.0),
        {"vard_frequency_hz": {"min": 1.40, "max": 1.48}},
        constraints={"resonance_modes": 1, "rotary_harmonics": [5]},
        options={"max_iterations": max_iterations, "starts": starts},
    )


def test_bounds_that_cannot_meet_the_margins_end_infeasible():
    result = optimize(OptimizeRequest.model_validate(vard_band_request(15, 2)))
    assert result.status == "infeasible"
    assert "closest design" in result.message
    assert 1.40 <= result.design["vard_frequency_hz"] <= 1.48
    assert result.optimized["success"] and result.baseline["success"]
    assert len(result.starts) == 2


def test_cli_optimize_prints_json(tmp_path):
    path = tmp_path / "req.json"
    path.write_text(json.dumps(vard_band_request(5, 1)))
    run = bha("optimize", str(path))
    assert run.returncode == 0, run.stderr
    out = json.loads(run.stdout)
    assert out["status"] in ("infeasible", "max_iterations") and "closest design" in out["message"]
    assert "case" in out and "design" in out


def test_optimized_case_resimulates_to_the_reported_severity(tmp_path):
    """`bha simulate` of the optimized case document gives the reported severity (1 %),
    and every margin of the request holds there."""
    doc = short_case(2.0, eccentricity_m=0.02)
    req = OptimizeRequest.model_validate(
        request(
            doc,
            {"shock_sub_stiffness_n_m": {"min": 5e5, "max": 5e7}},
            constraints={"resonance_modes": 1, "rotary_harmonics": [5]},
            options={"max_iterations": 3, "starts": 1},
        )
    )
    result = optimize(req)
    assert result.baseline["contact_severity_n"] > 0  # a design with wellbore contact
    path = tmp_path / "optimized.json"
    path.write_text(json.dumps(result.case))
    run = bha("simulate", str(path))
    assert run.returncode == 0, run.stderr
    resimulated = json.loads(run.stdout)
    reported = result.optimized["contact_severity_n"]
    assert resimulated["contact_severity_n"] == pytest.approx(reported, rel=0.01, abs=1e-6)
    assert result.case["string"][2]["axial_stiffness_n_m"] == pytest.approx(
        result.design["shock_sub_stiffness_n_m"]
    )
    assert result.message.startswith("best of")  # a design that meets every constraint
    assert len(result.margins) == 4  # axial 1 and lateral 1, against the VARD and rotary x5
    assert all(m["satisfied"] for m in result.margins)
    # the margins' frequencies are the full model's (the optimizer iterates on fewer modes);
    # 1e-5: the optimizer's margins leave out the torque's plane coupling, which the
    # reported frequencies include (measured 1e-6 here, 5 kN m torque on bit)
    lateral = resimulated["natural_frequencies_hz"]["lateral"][::2]
    for m in result.margins:
        if m["mode"].startswith("lateral"):
            index = int(m["mode"].split()[1]) - 1
            assert m["natural_frequency_hz"] == pytest.approx(lateral[index], rel=1e-5)

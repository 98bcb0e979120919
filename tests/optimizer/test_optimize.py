"""The optimization: statuses, honest results, infeasible requests, on short simulations."""

from __future__ import annotations

import json
import time

import numpy as np
import pytest

from documents.requests.optimize import OptimizeRequest
from model.examples import short_case
from optimizer.search import IMPROVEMENT, SAME
from optimizer.solve import optimize
from sweeps.executors import Serial
from tests.cli import bha, bha_process
from tests.optimizer.requests import request


def vard_band_request(max_iterations: int, starts: int) -> dict:
    """VARD frequency held within 3 % of the first axial mode (1.44 Hz), margin 10 %."""
    return request(
        short_case(1.0),
        {"vard_frequency_hz": {"min": 1.40, "max": 1.48}},
        constraints={"resonance_modes": 1, "rotary_harmonics": [5]},
        options={"max_iterations": max_iterations, "starts": starts},
    )


def test_an_infeasible_request_is_said_in_its_own_terms_and_quickly():
    """No design of the box meets the margin: the answer names the margin, the frequencies,
    by how much, and the variable that moves it, after the baseline's simulation and the
    closest design's alone."""
    start = time.perf_counter()
    result = optimize(OptimizeRequest.model_validate(vard_band_request(15, 2)), executor=Serial())
    assert time.perf_counter() - start < 60
    assert result.status == "infeasible" and not result.success
    assert "closest design" in result.message and "axial 1" in result.message
    why = result.infeasibility
    assert (why.family, why.mode, why.excitation.kind) == ("axial", 1, "vard")
    assert why.margin < why.required == 0.10
    assert why.natural_frequency_hz == pytest.approx(1.44, abs=0.01)
    assert why.moved_by == ["vard_frequency_hz"]
    assert 1.40 <= result.design.vard_frequency_hz <= 1.48
    assert result.optimized.success and result.baseline.success
    assert result.work.simulations <= 2


def test_the_closest_design_is_simulated_when_ipopt_lands_on_the_clipped_baseline(monkeypatch):
    """The baseline (25 Hz) lies outside the box and is simulated there; when IPOPT's most
    feasible design is, to the last bit, the baseline clipped into the box (as it is on
    some machines' BLAS), that in-box design is still simulated and diagnosed."""
    from optimizer import feasibility

    screened = []
    screen = feasibility.screen
    monkeypatch.setattr(
        feasibility, "screen", lambda *a: screened.append(screen(*a)) or screened[0]
    )
    monkeypatch.setattr(feasibility, "most_feasible", lambda *a: screened[0].points[0].copy())
    result = optimize(OptimizeRequest.model_validate(vard_band_request(15, 2)), executor=Serial())
    assert result.status == "infeasible" and "axial 1" in result.message
    assert [e.in_box for e in result.evaluations] == [False, True]
    assert result.design.vard_frequency_hz == pytest.approx(1.48)
    assert result.infeasibility.moved_by == ["vard_frequency_hz"]
    assert result.optimized.success


def test_a_margin_no_variable_moves_is_said_so():
    """The axial mode's margin to the VARD frequency is not moved by the shock sub when the
    VARD frequency cannot move: the diagnosis names no variable."""
    doc = request(
        short_case(1.0),
        {"stabilizer_positions_m": [{"stabilizer": 2, "min": 40, "max": 50}]},
        constraints={"resonance_modes": 1, "rotary_harmonics": [5]},
    )
    for comp in doc["case"]["string"]:
        if comp["kind"] == "vard_tool":
            comp["frequency_hz"] = 1.44  # on the first axial mode
    result = optimize(OptimizeRequest.model_validate(doc), executor=Serial())
    assert result.status == "infeasible"
    assert result.infeasibility.moved_by == []
    assert "moved by no variable of the request" in result.message


def test_cli_optimize_prints_json_and_progress(tmp_path):
    path = tmp_path / "req.json"
    path.write_text(json.dumps(vard_band_request(5, 1)))
    run = bha_process("optimize", str(path))
    assert run.returncode == 0, run.stderr
    out = json.loads(run.stdout)
    assert out["status"] == "infeasible" and "closest design" in out["message"]
    assert "case" in out and "design" in out
    assert "screening" in run.stderr  # the phase, on the progress bar


@pytest.fixture(scope="module")
def contact_result():
    """A shock-sub search on a case whose whirl goes through the wall at every stiffness."""
    req = OptimizeRequest.model_validate(
        request(
            short_case(2.0, eccentricity_m=0.02),
            {"shock_sub_stiffness_n_m": {"min": 5e5, "max": 5e7}},
            constraints={"resonance_modes": 1, "rotary_harmonics": [5]},
            options={"starts": 3, "max_evaluations": 7},
        )
    )
    return req, optimize(req)


def test_the_design_is_the_best_simulated_and_its_status_is_honest(contact_result):
    _, result = contact_result
    feasible = [e for e in result.evaluations if e.feasible]
    assert result.optimized.contact_severity_n == min(e.severity_n for e in feasible)
    assert result.objective.full_simulation_n == result.optimized.contact_severity_n
    assert result.baseline.contact_severity_n > 0  # a design with wellbore contact
    assert 4 <= result.work.simulations <= 7  # the baseline, 3 screened, proposals
    assert result.status in ("converged", "max_evaluations")  # contact: never optimal
    if result.status == "converged":
        minimum = result.objective.surrogate_minimum
        design = result.design.shock_sub_stiffness_n_m
        k_min = minimum.design.shock_sub_stiffness_n_m
        near = abs(np.log(k_min / design) / np.log(100)) <= SAME  # log axis, 5e5 to 5e7
        known = min(result.objective.full_simulation_n, result.objective.surrogate_n)
        assert near or minimum.surrogate_n >= (1 - IMPROVEMENT) * known
    sources = [e.source for e in result.evaluations]
    assert sources[0] == "baseline" and sources[1:4] == ["screened"] * 3
    assert all(e.predicted_n is not None for e in result.evaluations[4:])
    for e in result.evaluations[4:]:  # the interval the surrogate stated, about its mean
        low, high = e.predicted_interval_n
        assert low < e.predicted_n < high


def test_optimized_case_resimulates_to_the_reported_severity(contact_result, tmp_path):
    """`bha simulate` of the optimized case document gives the reported severity (1 %),
    and every margin of the request holds there."""
    _, result = contact_result
    path = tmp_path / "optimized.json"
    path.write_text(json.dumps(result.case.model_dump(mode="json")))
    run = bha("simulate", str(path))
    assert run.returncode == 0, run.stderr
    resimulated = json.loads(run.stdout)
    reported = result.optimized.contact_severity_n
    assert resimulated["contact_severity_n"] == pytest.approx(reported, rel=0.01, abs=1e-6)
    assert result.case.string[2].axial_stiffness_n_m == pytest.approx(
        result.design.shock_sub_stiffness_n_m
    )
    assert len(result.margins) == 4  # axial 1 and lateral 1, against the VARD and rotary x5
    assert all(m.satisfied for m in result.margins)
    # the margins' frequencies are the full model's (the optimizer iterates on fewer modes);
    # 1e-5: the optimizer's margins leave out the torque's plane coupling, which the
    # reported frequencies include (measured 1e-6 here, 5 kN m torque on bit)
    lateral = resimulated["natural_frequencies_hz"]["lateral"][::2]
    for m in result.margins:
        if m.family == "lateral":
            assert m.natural_frequency_hz == pytest.approx(lateral[m.mode - 1], rel=1e-5)


def test_the_search_on_a_dask_cluster_gives_the_pool_result(contact_result, dask_scheduler):
    """The same designs and severities when the simulations run on Dask workers."""
    from sweeps.executors import DaskCluster

    req, pooled = contact_result
    dask = optimize(req, executor=DaskCluster(dask_scheduler))
    assert dask.design == pooled.design and dask.status == pooled.status
    assert [e.severity_n for e in dask.evaluations] == [e.severity_n for e in pooled.evaluations]


class _FirstBatchOnly(Serial):
    """Simulates the first batch in full, then waits out the deadline: the search is out
    of time after the baseline and the screened designs, whatever the machine's speed."""

    def run(self, fn, tasks, deadline=None):
        yield from super().run(fn, tasks)
        time.sleep(max(0.0, deadline - time.monotonic()))


def test_past_its_time_limit_the_search_returns_its_best_design():
    """On the case of `contact_result` (contact at every stiffness: no early optimum)."""
    doc = request(
        short_case(1.0, eccentricity_m=0.02),
        {"shock_sub_stiffness_n_m": {"min": 5e5, "max": 5e7}},
        constraints={"resonance_modes": 1, "rotary_harmonics": [5]},
        options={"max_iterations": 5, "starts": 2, "max_evaluations": 20, "time_limit_s": 1.0},
    )
    result = optimize(OptimizeRequest.model_validate(doc), executor=_FirstBatchOnly())
    assert result.status == "time_limit" and not result.success
    assert "time limit reached" in result.message
    assert result.work.designs == 3 and result.work.ipopt_runs == 0  # no search round
    best = min((e for e in result.evaluations if e.feasible), key=lambda e: e.objective_n)
    assert result.design == best.design and result.objective.full_simulation_n == best.objective_n

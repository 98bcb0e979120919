"""Sweeps: the points of a grid and a sample, and the same results on every executor."""

from __future__ import annotations

import json

import numpy as np
import pytest

from documents.loading import parse_case
from documents.requests.sweep import Samples, SweepRequest
from model.analysis import run_simulation
from model.examples import short_case
from sweeps.executors import LocalPool, Serial
from sweeps.points import draw, point_case, points
from sweeps.run import run_sweep
from tests.cli import bha, bha_process


def _request(**sections) -> SweepRequest:
    return SweepRequest.model_validate({"case": short_case(1.0), **sections})


GRID = {"rotary_speed_rpm": [40.0, 60.0], "weight_on_bit_n": [50e3, 100e3]}
SAMPLES = {
    "count": 2,
    "seed": 7,
    "distributions": {"formation_axial_stiffness_n_m": {"kind": "uniform", "min": 5e7, "max": 2e8}},
}


def test_grid_product_then_samples_in_order():
    request = _request(grid=GRID, samples=SAMPLES)
    got = points(request)
    assert len(got) == 8
    assert [(p["rotary_speed_rpm"], p["weight_on_bit_n"]) for p in got[::2]] == [
        (40.0, 50e3),
        (40.0, 100e3),
        (60.0, 50e3),
        (60.0, 100e3),
    ]
    assert got[0]["formation_axial_stiffness_n_m"] == got[2]["formation_axial_stiffness_n_m"]
    assert points(request) == got  # the seed makes it reproducible


def test_lognormal_sample_has_the_asked_mean_and_std():
    samples = Samples.model_validate(
        {
            "count": 10_000,
            "seed": 1,
            "distributions": {"mud_density_kg_m3": {"kind": "lognormal", "mean": 1200, "std": 60}},
        }
    )
    values = np.array([p["mud_density_kg_m3"] for p in draw(samples)])
    assert values.min() > 0
    assert values.mean() == pytest.approx(1200, abs=4 * 60 / 100)  # 4 standard errors
    assert values.std() == pytest.approx(60, rel=0.05)


def test_point_case_writes_each_input_where_the_model_reads_it():
    doc = point_case(
        short_case(1.0),
        {"rotary_speed_rpm": 70.0, "vard_frequency_hz": 18.0, "mud_density_kg_m3": 1300.0},
    )
    case = parse_case(doc)
    vard = next(c for c in case.string if c.kind == "vard_tool")
    assert case.operation.rotary_speed_rpm == 70.0 and vard.frequency_hz == 18.0
    assert case.wellbore.mud_density_kg_m3 == 1300.0


def test_request_errors_name_the_field():
    with pytest.raises(ValueError, match="grid"):
        _request()
    doc = short_case(1.0)
    doc["string"] = [c for c in doc["string"] if c["kind"] != "shock_sub"]
    with pytest.raises(ValueError, match=r"shock_sub_stiffness_n_m\n.*the case has no shock_sub"):
        SweepRequest.model_validate({"case": doc, "grid": {"shock_sub_stiffness_n_m": [1e6]}})


@pytest.fixture(scope="module")
def serial():
    request = _request(grid=GRID, samples=SAMPLES)
    return request, run_sweep(request, Serial()).to_dict()


def test_serial_points_are_the_model_s_own_simulations(serial):
    request, result = serial
    first = result["points"][0]
    direct, _ = run_simulation(parse_case(point_case(short_case(1.0), first["inputs"])))
    assert first["contact_severity_n"] == pytest.approx(direct.contact_severity_n, rel=1e-9)
    first_grid_point = {"rotary_speed_rpm": 40.0, "weight_on_bit_n": 50e3}
    assert result["statistics"][0]["grid_point"] == first_grid_point
    pair = [p["contact_severity_n"] for p in result["points"][:2]]
    assert result["statistics"][0]["worst_n"] == max(pair)
    assert result["statistics"][0]["mean_n"] == pytest.approx(np.mean(pair))


def _without_build_time(result: dict) -> list[dict]:
    return [{k: v for k, v in p.items() if k != "build_s"} for p in result["points"]]


def test_process_pool_and_dask_give_exactly_the_serial_results(serial, dask_scheduler):
    from sweeps.executors import DaskCluster

    request, expected = serial
    pooled = run_sweep(request, LocalPool(workers=2)).to_dict()
    assert _without_build_time(pooled) == _without_build_time(expected)
    progress = []
    dask = run_sweep(request, DaskCluster(dask_scheduler), lambda *p: progress.append(p)).to_dict()
    assert progress[-1] == (8, 8) and len(progress) == 8
    assert _without_build_time(dask) == _without_build_time(expected)
    assert dask["work"]["workers"] == 2 and dask["work"]["executor"] == "dask"
    for result in (pooled, dask):  # the model is built once per worker, not per point
        assert sum(p["build_s"] > 0.5 for p in result["points"]) <= 2


def test_a_point_that_buckles_is_reported_not_fatal():
    request = _request(grid={"weight_on_bit_n": [50e3, 5e6]})
    result = run_sweep(request, Serial()).to_dict()
    good, bad = result["points"]
    assert good["success"] and bad["status"] == "invalid"
    assert bad["error"].startswith("operation.weight_on_bit_n: ")
    assert result["work"]["invalid_or_failed"] == 1


def test_cli_sweep_prints_json_and_refuses_bad_requests(tmp_path):
    path = tmp_path / "sweep.json"
    path.write_text(json.dumps({"case": short_case(0.5), "grid": {"rotary_speed_rpm": [50.0]}}))
    run = bha_process("sweep", str(path))  # the entry point
    assert run.returncode == 0, run.stderr
    assert json.loads(run.stdout)["points"][0]["inputs"] == {"rotary_speed_rpm": 50.0}
    assert "points" in run.stderr  # the progress bar
    path.write_text(json.dumps({"case": short_case(0.5), "grid": {"rotary_speed_rpm": []}}))
    run = bha("sweep", str(path))
    assert run.returncode == 2 and "grid.rotary_speed_rpm" in run.stderr


def test_a_map_over_the_inclination():
    """Inclination as a grid input: each point is its own hole (vertical: no side force, the
    vibration severity is the contact severity; 30 degrees: the BHA drops angle and rests)."""
    result = run_sweep(_request(grid={"inclination_deg": [0.0, 30.0]}), Serial()).to_dict()
    vertical, inclined = result["points"]
    assert [p["inputs"] for p in result["points"]] == [
        {"inclination_deg": 0.0},
        {"inclination_deg": 30.0},
    ]
    assert vertical["bit_side_force_n"] == 0.0
    assert vertical["vibration_severity_n"] == vertical["contact_severity_n"]
    assert inclined["bit_side_force_n"] < -1e3
    assert sum(c["static_force_n"] for c in inclined["contact"]) > 1e3


def test_statistics_summarise_the_vibration_severity_too(serial):
    """Per grid point: the contact severity's statistics as before and the vibration
    severity's under `vibration_` keys; in a vertical well the two are the same."""
    _, result = serial
    for s in result["statistics"]:
        for key in ("mean_n", "p50_n", "p90_n", "worst_n"):
            assert s[f"vibration_{key}"] == s[key]
    request = _request(grid={"inclination_deg": [30.0]}, samples=SAMPLES)
    inclined = run_sweep(request, Serial()).to_dict()
    (s,) = inclined["statistics"]
    vibration = [p["vibration_severity_n"] for p in inclined["points"]]
    contact = [p["contact_severity_n"] for p in inclined["points"]]
    assert s["count"] == 2 and s["failed"] == 0
    assert s["vibration_worst_n"] == max(vibration) and s["worst_n"] == max(contact)
    assert s["vibration_mean_n"] == pytest.approx(np.mean(vibration))
    assert s["vibration_p90_n"] == pytest.approx(np.percentile(vibration, 90))
    assert s["vibration_mean_n"] != s["mean_n"]  # the resting wall force is not vibration


def test_points_past_the_deadline_are_not_run():
    """A deadline already passed: no point runs, each says why, the result is whole."""
    import time

    request = _request(grid=GRID)
    result = run_sweep(request, Serial(), deadline=time.monotonic())
    assert [p.status for p in result.points] == ["not_run"] * 4
    assert result.work.not_run == result.work.invalid_or_failed == 4
    assert [p.inputs for p in result.points] == points(request)


def test_a_pool_run_returns_at_its_deadline_without_waiting_for_running_tasks():
    import time

    pool = LocalPool(workers=2)
    start = time.monotonic()
    finished = list(pool.run(time.sleep, [(3.0,), (3.0,)], deadline=start + 0.5))
    assert finished == [] and time.monotonic() - start < 2.0


def test_a_pool_builds_models_as_the_process_that_started_it(tmp_path):
    """Its workers take this process's cache limits and compile options (the service's
    settings in a job process), not their environment's."""
    from model import build
    from model.cache import CacheLimits
    from model.compile_options import CompileOptions

    before = build.process_settings()
    ours = (CacheLimits(models=3, integrators=2), CompileOptions("wait", tmp_path))
    try:
        build.limit_caches(ours[0])
        build.compile_models(ours[1])
        pool = LocalPool(workers=1, initializer=build.worker_initializer())
        (answer,) = pool.run(build.process_settings, [()])
    finally:
        build.limit_caches(before[0])
        build.compile_models(before[1])
    assert answer == (0, ours)

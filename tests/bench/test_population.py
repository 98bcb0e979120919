"""The population benchmark (bench/population.py), run as a program as a test runs a
bench: its requests (those it keeps, and that their seeds still draw them), their sets,
the grid's simulation cache (bench/simulation_cache.py) on a 2 x 2 grid of a request with
two variables (four simulations of 2.5 s, run twice, on one worker), and the table."""

from __future__ import annotations

import hashlib
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from documents.requests.optimize import OptimizeRequest
from model.analysis import run_modes
from model.build import built_model
from model.windows import placed_case_parameters
from optimizer.design import design_case, design_variables
from optimizer.feasibility import FEASIBLE, slack
from optimizer.problem import build_problem
from optimizer.solve import design_model_case

ROOT = Path(__file__).resolve().parents[2]
IN = 0.0254
HOLES_IN = {8.5, 9.875, 12.25, 14.75, 17.5}  # 8-1/2 to 17-1/2 in
NEAR = 0.10  # the rotary speed within 10 % of a lateral critical speed


def bench(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    run = subprocess.run(
        [sys.executable, "-m", "bench.population", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert run.returncode == 0, run.stderr[-4000:]
    return run


REQUESTS = ROOT / "bench" / "population" / "requests"  # the population the benchmark keeps


@pytest.fixture(scope="module")
def requests() -> dict[str, dict[int, OptimizeRequest]]:
    return {
        name: {
            int(p.stem.split("-")[1]): OptimizeRequest.model_validate_json(p.read_text())
            for p in sorted((REQUESTS / name).glob("seed-*.json"))
        }
        for name in ("development", "held-out")
    }


def every(requests) -> list[OptimizeRequest]:
    return [r for s in requests.values() for r in s.values()]


def variable_count(request: OptimizeRequest) -> int:
    v = request.variables
    tools = [v.shock_sub_stiffness_n_m, v.vard_frequency_hz]
    return sum(t is not None for t in tools) + len(v.stabilizer_positions_m)


def test_the_sets_are_disjoint_and_of_eight_seeds_at_least(requests):
    development, held_out = (set(requests[name]) for name in ("development", "held-out"))
    assert len(development) >= 8 and len(held_out) >= 8
    assert not development & held_out


def test_the_kept_requests_are_what_their_seeds_draw(tmp_path, requests):
    seeds = [sorted(requests["development"])[1], sorted(requests["held-out"])[3]]
    bench("--write-requests", str(tmp_path), "--seeds", *map(str, seeds))
    for name, seed in zip(("development", "held-out"), seeds, strict=True):
        path = f"{name}/seed-{seed:04d}.json"
        assert (tmp_path / path).read_text() == (REQUESTS / path).read_text()
    assert len({r.case.model_dump_json() for r in every(requests)}) == len(every(requests))


def test_every_request_is_a_short_vertical_case_on_the_issues_budget(requests):
    durations = set()
    for request in every(requests):
        case = request.case
        durations.add(case.simulation.duration_s)
        assert case.wellbore.inclination_deg == 0
        assert request.options.max_evaluations == 40
        assert 2 <= variable_count(request) <= 4
        collars = [c for c in case.string if c.kind == "collar"]
        assert all(0.005 <= c.mass_eccentricity_m <= 0.020 for c in collars)
        hole = case.wellbore.hole_diameter_m
        for stab in (c for c in case.string if c.kind == "stabilizer"):
            assert 2e-3 <= hole - stab.blade_diameter_m <= 5e-3  # a few mm under gauge
            assert 0.04 <= hole - stab.outer_diameter_m  # collars well inside the hole
        assert 0.02 <= request.constraints.resonance_margin <= 0.10
        assert 2 <= request.constraints.resonance_modes <= 4
    assert len(durations) == 1 and 2 <= durations.pop() <= 3


def test_the_population_covers_the_ranges_asked(requests):
    cases = [r.case for r in every(requests)]
    holes = {min(HOLES_IN, key=lambda h: abs(h * IN - c.wellbore.hole_diameter_m)) for c in cases}
    assert holes == HOLES_IN
    assert {sum(k.kind == "stabilizer" for k in c.string) for c in cases} == {2, 3, 4, 5}
    assert {variable_count(r) for r in every(requests)} == {2, 3, 4}
    for kind in ("shock_sub", "vard_tool"):
        assert {any(k.kind == kind for k in c.string) for c in cases} == {True, False}
    v = [r.variables for r in every(requests)]
    assert any(x.stabilizer_positions_m for x in v) and any(not x.stabilizer_positions_m for x in v)
    assert any(x.shock_sub_stiffness_n_m for x in v) and any(x.vard_frequency_hz for x in v)
    assert len({r.constraints.resonance_modes for r in every(requests)}) == 3


@pytest.mark.parametrize("name, index", [("development", 0), ("development", 3), ("held-out", 7)])
def test_the_rotary_speed_is_near_a_lateral_critical_speed_of_its_own_case(requests, name, index):
    case = requests[name][sorted(requests[name])[index]].case
    lateral = run_modes(case).natural_frequencies_hz.lateral_per_mode
    rpm = case.operation.rotary_speed_rpm
    assert min(abs(rpm / (60 * f) - 1) for f in lateral) <= NEAR + 0.005


def test_the_baseline_meets_the_constraints_so_some_design_does(requests):
    request = requests["held-out"][sorted(requests["held-out"])[2]]
    model = built_model(design_model_case(request))
    p0 = placed_case_parameters(request.case)
    variables = design_variables(request, model, p0)
    problem = build_problem(model, request, p0, variables)
    assert slack(problem, np.array([v.baseline for v in variables])) >= -FEASIBLE


def grid_only(tree: Path, seed: int, cache: Path) -> dict:
    out = cache.parent / "grid.json"
    args = ["--grid-only", "--points", "2", "--workers", "1", "--cache", str(cache), "-o", str(out)]
    bench(*args, "--seeds", str(seed), cwd=tree)
    return json.loads(out.read_text())["rows"][0]["grid"]


def test_the_cache_keeps_a_grid_for_a_new_search_not_for_a_new_model(requests, tmp_path):
    seed, request = next(
        (s, r) for s, r in sorted(requests["development"].items()) if variable_count(r) == 2
    )
    tree = tmp_path / "tree"  # a copy of the sources, changed below
    for name in ("bench", "documents", "model", "optimizer", "sweeps"):
        shutil.copytree(ROOT / name, tree / name, ignore=shutil.ignore_patterns("__pycache__"))
    cache = tmp_path / "cache"
    first = grid_only(tree, seed, cache)
    assert first["size"] == 4 and first["run"] == first["simulated"] > 0
    path = cache / f"seed-{seed:04d}.jsonl"
    lines = [json.loads(line) for line in path.read_text().splitlines()]
    assert len(lines) == first["simulated"]
    fields = {"key", "model_version", "contact_severity_n", "bit_dynamic_amplitude_n"}
    assert all(fields | {"success", "message", "wall_s"} <= set(r) for r in lines)
    assert all(r["contact_severity_n"] > 0 for r in lines if r["success"])  # contact stays

    # The key: SHA-256 of the design case's canonical JSON, which a case field changes.
    model = built_model(design_model_case(request))
    variables = design_variables(request, model, placed_case_parameters(request.case))
    point = first["points"][0]
    case = design_case(request.case, model, variables, np.array(point["x"])).model_dump()
    assert point["key"] == hashlib.sha256(canonical(case)).hexdigest()
    case["operation"]["rotary_speed_rpm"] += 0.1
    assert hashlib.sha256(canonical(case)).hexdigest() not in {r["key"] for r in lines}

    with (tree / "optimizer" / "search.py").open("a") as search:
        search.write("\n# a new search\n")
    again = grid_only(tree, seed, cache)  # read back from the cache: nothing simulated
    assert again["run"] == 0 and again["cached"] == first["simulated"]
    assert again["best"] == first["best"] and again["feasible"] == first["feasible"]

    with (tree / "model" / "contact.py").open("a") as contact:
        contact.write("\n# a new contact law\n")
    renewed = grid_only(tree, seed, cache)
    assert renewed["run"] == first["simulated"] and renewed["cached"] == 0
    versions = [json.loads(line)["model_version"] for line in path.read_text().splitlines()]
    assert len(versions) == 2 * len(lines) and len(set(versions)) == 2


def canonical(doc: dict) -> bytes:
    return json.dumps(doc, sort_keys=True, separators=(",", ":")).encode()


def comparison(seed: int, set_: str, ratio: float | None, status: str, wall: float) -> dict:
    best = None if ratio is None else {"severity_n": 1000.0}
    return {
        "seed": seed,
        "set": set_,
        "hole_in": 8.5,
        "stabilizers": 3,
        "variables": ["stabilizer 1", "vard_frequency_hz"],
        "baseline_severity_n": 2000.0,
        "optimized_severity_n": 1000.0 * (ratio or 1),
        "status": status,
        "designs_simulated": 12,
        "optimizer_wall_time_s": 30.0,
        "grid": {"feasible": 20 if best else 0, "size": 25, "best": best, "wall_time_s": 60.0},
        "ratio": ratio,
        "within_tolerance": None if ratio is None else ratio <= 1.02,
        "wall_time_ratio": wall,
    }


def test_the_table_of_a_saved_comparison_counts_each_set_apart(tmp_path):
    rows = [
        comparison(0, "development", 1.0, "optimal", 0.5),
        comparison(1, "development", 1.05, "optimal", 0.4),
        comparison(2, "development", 0.9, "max_evaluations", 0.3),
        comparison(3, "development", 1.04, "converged", 0.35),
        comparison(1000, "held-out", None, "infeasible", 0.1),
    ]
    saved, out = tmp_path / "saved.json", tmp_path / "table.json"
    saved.write_text(json.dumps({"rows": rows}))
    printed = bench("--from", str(saved), "-o", str(out)).stdout
    sets = json.loads(out.read_text())["sets"]
    assert sets["development"] == {
        "requests": 4,
        "compared": 4,
        "median_ratio": pytest.approx(1.02),
        "within_tolerance": pytest.approx(2 / 4),
        "median_wall_time_ratio": pytest.approx(0.375),
        "optimal_beaten": 1,  # seed 1: optimal, yet the grid is 5 % better
        "converged_beaten": 1,  # seed 3: converged, yet the grid is 4 % better
    }
    assert sets["held-out"]["compared"] == 0 and sets["held-out"]["median_ratio"] is None
    assert "| development | 4 | 4 | 1.020 | 50 % | 0.38 | 1 | 1 |" in printed
    assert "| 1 | development | 8.5 | 3 | stabilizer 1, vard_frequency_hz |" in printed

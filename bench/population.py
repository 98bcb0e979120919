"""A population of optimize requests the optimizer was never tuned on, against a grid.

Each request is drawn from a seed (`population_request`): a vertical hole of 8-1/2 to
17-1/2 in with the collars, blades and pipe that go with it, 2 to 5 stabilizers, eccentric
collars (5-20 mm) turning within 10 % of one of the BHA's own lateral critical speeds,
the stabilizers either side of the span that mode whirls in left where they are, and the
baseline in contact with the wall (so that no design removes the contact: checked on the
corners of five requests, docs/optimizer.md), with or without shock sub and VARD tool,
2 to 4 design variables and resonance margins of 2-10 % on 2-4 modes that the baseline
meets. Two disjoint seed sets: `DEVELOPMENT`, to tune on, and `HELD_OUT`, never tuned on.

The requests are kept in bench/population/requests (written by `--write-requests`, which
draws them; a test checks that the drawing still gives them). For each the optimizer (run
fresh) is held against a grid even in its unit coordinates (bench/grid.py), whose full
simulations are kept in bench/population/cache (bench/simulation_cache.py): a change of
the search leaves them valid. Run:
.venv/bin/python -m bench.population [--set development|held-out|all] [--seeds S ...]
[--points 5] [--grid-only] [-o FILE] (`--write-requests DIR`: the requests alone;
`--from FILE`: the table of a saved comparison).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import time
from pathlib import Path

import numpy as np
from pydantic import ValidationError

from bench import simulation_cache
from bench.grid import grid_designs, versus
from documents.case import Case
from documents.heights import support_heights
from documents.loading import CaseError
from documents.requests.optimize import OptimizeRequest
from model.analysis import run_modes, run_simulation
from model.build import worker_initializer
from model.outputs import resonance
from optimizer.solve import DESIGN_AXIAL_MODES, DESIGN_LATERAL_MODES, optimize
from sweeps.executors import Executor, LocalPool

DEVELOPMENT = list(range(8))  # seeds of the requests one may tune on
HELD_OUT = list(range(1000, 1008))  # seeds of the requests never tuned on
SETS = {"development": DEVELOPMENT, "held-out": HELD_OUT}

IN = 0.0254  # m per inch
# Hole (in): collar ODs (in) and the drill pipe's OD and ID (in) run in it.
HOLES = {
    8.5: {"collars": (6.5,), "pipe": (4.5, 3.826)},
    9.875: {"collars": (6.75, 8.0), "pipe": (5.0, 4.276)},
    12.25: {"collars": (8.0,), "pipe": (5.0, 4.276)},
    14.75: {"collars": (8.0, 9.5), "pipe": (5.5, 4.778)},
    17.5: {"collars": (9.5, 11.0), "pipe": (5.5, 4.778)},
}
CRITICAL_RPM = (40.0, 150.0)  # the lateral critical speeds the rotary speed is put near, rpm
NEAR = 0.10  # the rotary speed lies within this fraction of the critical speed
DURATION_S = 2.5  # simulated time of every design, grid and search alike, s
ATTEMPTS = 50  # draws of one seed before giving up
RPM_DRAWS = 20  # draws of the rotary speed of one BHA before drawing another
CACHE = Path(__file__).resolve().parent / "population" / "cache"
REQUESTS = Path(__file__).resolve().parent / "population" / "requests"  # --write-requests


def population_request(seed: int) -> dict:
    """The optimize request document of a seed: the first draw of numpy's default_rng(seed)
    that validates, does not buckle, has a lateral critical speed in CRITICAL_RPM and a
    rotary speed near it whose baseline meets the margins (so some design does), has two
    variables besides the stabilizers either side of the span that mode whirls in, and whose
    baseline's full simulation touches the wall."""
    rng = np.random.default_rng(seed)
    for _ in range(ATTEMPTS):
        doc, tools = _draw(rng, seed)
        try:
            case = Case.model_validate(doc["case"])
            modes = run_modes(_design_resolution(case))
        except (ValidationError, CaseError):  # invalid, buckles, or no static state
            continue
        operating = _operating_point(rng, case, modes)
        if operating is None:
            continue
        rpm, critical_hz, span = operating
        doc["case"]["operation"]["rotary_speed_rpm"] = rpm
        doc["case"]["description"] += (
            f" Rotary speed {rpm} rpm near the lateral critical speed {60 * critical_hz:.1f} "
            f"rpm ({critical_hz:.3f} Hz), whose mode whirls in span {span} (its stabilizers stay)."
        )
        doc["variables"] = _variables(rng, doc["case"]["string"], tools, {span - 1, span})
        try:
            request = OptimizeRequest.model_validate(doc)
            baseline, _ = run_simulation(request.case, detail=False)
        except (ValidationError, CaseError):  # fewer than two variables, or no static state
            continue
        if baseline.success and baseline.contact_severity_n > 0:
            return doc
    raise RuntimeError(f"seed {seed}: no valid request in {ATTEMPTS} draws")


def _design_resolution(case: Case) -> Case:
    """The case at the optimizer's constraint resolution (the same lowest frequencies)."""
    doc = case.model_dump()
    doc["simulation"].update(axial_modes=DESIGN_AXIAL_MODES, lateral_modes=DESIGN_LATERAL_MODES)
    return Case.model_validate(doc)


def _operating_point(rng, case: Case, modes) -> tuple[float, float, int] | None:
    """A rotary speed (rpm) within NEAR of a lateral critical speed in CRITICAL_RPM at which
    the baseline meets every margin (up to RPM_DRAWS draws), that critical frequency (Hz) and
    the span its mode whirls in (its largest deflection); None if there is none."""
    frequencies = modes.natural_frequencies_hz
    lateral = frequencies.lateral_per_mode
    candidates = [i for i, f in enumerate(lateral) if _in_range(60 * f)]
    if not candidates:
        return None
    mode = int(rng.choice(candidates))
    vard = [c for c in case.string if c.kind == "vard_tool" and c.force_amplitude_n > 0]
    vard_hz = vard[0].frequency_hz if vard else None
    for _ in range(RPM_DRAWS):
        rpm = round(60 * lateral[mode] * float(rng.uniform(1 - NEAR, 1 + NEAR)), 1)
        if resonance(frequencies, case.resonance, rpm, vard_hz).satisfied:
            break
    else:
        return None
    shapes = modes.mode_shapes
    peak_m = shapes.lateral_heights_m[int(np.argmax(np.abs(shapes.lateral[mode])))]
    stabs = [i for i, c in enumerate(case.string) if c.kind == "stabilizer"]
    supports = support_heights(stabs, np.array([c.length_m for c in case.string]))
    span = int(np.clip(np.searchsorted(supports, peak_m) - 1, 0, len(stabs) - 1))
    return rpm, lateral[mode], span


def _in_range(rpm: float) -> bool:
    low, high = CRITICAL_RPM
    return low / (1 - NEAR) <= rpm <= high / (1 + NEAR)


def _draw(rng: np.random.Generator, seed: int) -> tuple[dict, dict]:
    """One draw of the request, its rotary speed and variables still to be set from its
    modes, and the tools' baseline values (N/m, Hz)."""
    hole_in = list(HOLES)[seed % len(HOLES)]  # 5 sizes and 4 counts cycle: 8 seeds hold all
    collar_in = float(rng.choice(HOLES[hole_in]["collars"]))
    stabilizers = 2 + seed % 4
    shock_sub, vard = bool(rng.random() < 0.6), bool(rng.random() < 0.6)
    eccentricity_m = round(float(rng.uniform(0.005, 0.020)), 4)
    string, tools = _string(rng, hole_in, collar_in, stabilizers, shock_sub, vard, eccentricity_m)
    case = {
        "schema_version": 1,
        "name": f"population-{seed:04d}",
        "description": (
            f"Population seed {seed}: vertical {hole_in} in hole, {collar_in} in collars "
            f"({1e3 * eccentricity_m:.1f} mm mass eccentricity), {stabilizers} stabilizers"
            f"{', shock sub' if shock_sub else ''}{', VARD tool' if vard else ''}."
        ),
        "wellbore": {
            "hole_diameter_m": round(hole_in * IN, 4),
            "mud_density_kg_m3": round(float(rng.uniform(1050, 1500)), -1),
            "added_mass_coefficient": 1.0,
            "viscous_damping_n_s_m2": round(float(rng.uniform(60, 120))),
            "formation_youngs_modulus_pa": round(float(rng.uniform(1.5e10, 3e10)), -8),
            "formation_poisson_ratio": round(float(rng.uniform(0.2, 0.3)), 2),
            "formation_axial_stiffness_n_m": round(float(rng.uniform(8e7, 1.5e8)), -6),
        },
        "string": string,
        "operation": {
            "weight_on_bit_n": round(hole_in * float(rng.uniform(5e3, 10e3)), -2),
            "rotary_speed_rpm": 60.0,  # set from the modes
            "torque_on_bit_n_m": round(hole_in * float(rng.uniform(300, 700)), -1),
        },
        "simulation": {"duration_s": DURATION_S, "output_sample_rate_hz": 1000.0},
    }
    constraints = {
        "resonance_margin": round(float(rng.uniform(0.02, 0.10)), 3),
        "resonance_modes": int(rng.integers(2, 5)),
        "rotary_harmonics": [1, 2, 3],
        "min_stabilizer_spacing_m": 3.0,
    }
    case["resonance"] = {
        "margin": constraints["resonance_margin"],
        "modes": constraints["resonance_modes"],
        "rotary_harmonics": constraints["rotary_harmonics"],
    }
    request = {
        "case": case,
        "variables": {},  # drawn once the whirling span is known
        "constraints": constraints,
        "options": {"max_iterations": 50, "starts": 8, "max_evaluations": 40},
    }
    return request, tools


def _string(rng, hole_in, collar_in, stabilizers, shock_sub, vard, eccentricity_m):
    """The components from the bit up, and the tools' baseline values (N/m, Hz)."""
    od, bore = round(collar_in * IN, 4), round((2.8125 if collar_in < 9 else 3.0) * IN, 4)
    body = {"outer_diameter_m": od, "inner_diameter_m": bore}
    bit = {"kind": "bit", "length_m": round(0.025 * hole_in, 2)}
    string = [{**bit, "outer_diameter_m": round(hole_in * IN, 4), "inner_diameter_m": bore}]
    tools, tool = {}, {"length_m": round(1.8 + 0.1 * hole_in, 2), **body}
    if vard:
        tools["vard_frequency_hz"] = round(float(rng.uniform(18, 30)), 1)
        force_n = round(hole_in * float(rng.uniform(1.2e3, 2e3)), -2)
        string.append(
            {
                "kind": "vard_tool",
                **tool,
                "force_amplitude_n": force_n,
                "frequency_hz": tools["vard_frequency_hz"],
            }
        )
    if shock_sub:
        tools["shock_sub_stiffness_n_m"] = float(f"{10 ** rng.uniform(6.5, 7.3):.2g}")
        damping = round(float(rng.uniform(1.5e4, 3e4)), -3)
        string.append(
            {
                "kind": "shock_sub",
                **tool,
                "axial_stiffness_n_m": tools["shock_sub_stiffness_n_m"],
                "axial_damping_n_s_m": damping,
            }
        )
    string += _stabilized(rng, hole_in, body, stabilizers, eccentricity_m)
    return string + _pipe(rng, hole_in, sum(c["length_m"] for c in string)), tools


def _stabilized(rng, hole_in, body: dict, stabilizers: int, eccentricity_m: float) -> list:
    """Stabilizers (blades a few mm under gauge), each with eccentric collars above it:
    6-28 m between stabilizers, 25-60 m above the top one."""
    blade_m = round(hole_in * IN - float(rng.uniform(2.5e-3, 4.5e-3)), 4)
    length_m = round(0.8 + 0.055 * hole_in, 2)
    stabilizer = {"kind": "stabilizer", "length_m": length_m, **body, "blade_diameter_m": blade_m}
    collar = {"kind": "collar", **body, "mass_eccentricity_m": eccentricity_m}
    out = []
    for span_m in [*rng.uniform(6, 28, stabilizers - 1), rng.uniform(25, 60)]:
        out += [dict(stabilizer), {**collar, "length_m": round(float(span_m), 1)}]
    return out


def _pipe(rng, hole_in, bha_m: float) -> list:
    """Heavy-weight pipe (half the draws; 80-150 m, the drill pipe's OD, 60 % bore) and
    drill pipe to a depth of 1000-3000 m."""
    od, bore = (round(d * IN, 4) for d in HOLES[hole_in]["pipe"])
    out = []
    if rng.random() < 0.5:
        hwdp_m = round(float(rng.uniform(80, 150)), 1)
        out.append(
            {
                "kind": "hwdp",
                "length_m": hwdp_m,
                "outer_diameter_m": od,
                "inner_diameter_m": round(0.6 * od, 4),
            }
        )
    pipe_m = round(float(rng.uniform(1000, 3000)) - bha_m - sum(c["length_m"] for c in out), 1)
    kind = {"kind": "drill_pipe", "length_m": pipe_m}
    return [*out, {**kind, "outer_diameter_m": od, "inner_diameter_m": bore}]


def _variables(rng, string: list[dict], tools: dict, locked: set[int]) -> dict:
    """2 to 4 of the design variables the string allows: the tools' values in windows about
    their baselines, stabilizers between collars (not the `locked` ones) in windows that
    leave collar beside them (at most 3 m, or 30 % of the collar, each way)."""
    kinds = [c["kind"] for c in string]
    stabs = [i for i, k in enumerate(kinds) if k == "stabilizer"]
    lengths = np.array([c["length_m"] for c in string])
    centres = support_heights(stabs, lengths)[1:]
    movable = [
        j
        for j, i in enumerate(stabs)
        if kinds[i - 1] == kinds[i + 1] == "collar" and j not in locked
    ]
    choices = [*tools, *(("stabilizer", j) for j in movable)]
    if len(choices) < 2:
        return {}  # fails validation: the seed draws again
    count = int(rng.integers(2, min(4, len(choices)) + 1))
    chosen = sorted(rng.choice(len(choices), count, replace=False))
    out: dict = {}
    for k in chosen:
        choice = choices[k]
        if choice == "shock_sub_stiffness_n_m":
            k0 = tools[choice]
            low, high = k0 / 10 ** rng.uniform(0.7, 1.3), k0 * 10 ** rng.uniform(0.4, 1.0)
            out[choice] = {"min": float(f"{low:.2g}"), "max": float(f"{high:.2g}")}
        elif choice == "vard_frequency_hz":
            f0 = tools[choice]
            out[choice] = {
                "min": round(f0 - float(rng.uniform(4, 10)), 1),
                "max": round(f0 + float(rng.uniform(4, 10)), 1),
            }
        else:
            j = choice[1]
            i, h = stabs[j], float(centres[j])
            down = rng.uniform(0.3, 1) * min(3.0, 0.3 * lengths[i - 1])
            up = rng.uniform(0.3, 1) * min(3.0, 0.3 * lengths[i + 1])
            out.setdefault("stabilizer_positions_m", []).append(
                {"stabilizer": j, "min": round(float(h - down), 1), "max": round(float(h + up), 1)}
            )
    return out


def set_of(seed: int) -> str:
    return next((name for name, seeds in SETS.items() if seed in seeds), "other")


def request_path(folder: Path, seed: int) -> Path:
    return folder / set_of(seed) / f"seed-{seed:04d}.json"


def request_of(seed: int) -> OptimizeRequest:
    """The seed's request as written in REQUESTS (the population the benchmark keeps, so a
    change of the model does not change it unseen), or drawn when it is not there."""
    path = request_path(REQUESTS, seed)
    if path.exists():
        return OptimizeRequest.model_validate_json(path.read_text())
    return OptimizeRequest.model_validate(population_request(seed))


def cache_file(cache: Path, seed: int) -> Path:
    return cache / f"seed-{seed:04d}.jsonl"


def grid_evaluation(request: OptimizeRequest, path: Path, points: int, executor: Executor) -> dict:
    """The request's grid (bench.grid's points that meet the margins and spacing), each
    point's full simulation taken from the cache file or run on the executor and cached; the
    best point at or above the bit-force floor. Wall time: the grid's screening and the
    simulations run, measured, plus the cached ones' wall seconds over the process count."""
    start = time.perf_counter()
    size, met = grid_designs(request, points)
    records = simulation_cache.load(path)
    cases = [m["case"].model_dump() for m in met]
    keys = [simulation_cache.case_key(c) for c in cases]
    cached = {k: records[k] for k in keys if k in records}
    missing = list({k: (c,) for k, c in zip(keys, cases, strict=True) if k not in cached}.values())
    for _, record in executor.run(simulation_cache.simulate_record, missing):
        simulation_cache.append(path, record)
        records[record["key"]] = record
    floor = request.constraints.min_bit_dynamic_amplitude_n or 0.0
    rows = [
        {"z": m["z"], "x": m["x"].tolist(), "key": k, "severity_n": r["contact_severity_n"]}
        for m, k, r in zip(met, keys, (records[k] for k in keys), strict=True)
        if r["contact_severity_n"] is not None and r["bit_dynamic_amplitude_n"] >= floor
    ]
    measured = time.perf_counter() - start
    return {
        "size": size,
        "simulated": len(met),
        "run": len(missing),
        "cached": len(cached),
        "feasible": len(rows),
        "best": min(rows, key=lambda r: r["severity_n"], default=None),
        "points": rows,
        "wall_time_s": measured + sum(r["wall_s"] for r in cached.values()) / executor.workers,
    }


def compare(seed: int, points: int, pool: Executor, cache: Path = CACHE) -> dict:
    """The optimizer, run fresh, against the request's grid on the same executor."""
    request = request_of(seed)
    result = optimize(request, executor=pool)
    grid = grid_evaluation(request, cache_file(cache, seed), points, pool)
    optimized = None if result.optimized is None else result.optimized.contact_severity_n
    best = grid["best"]["severity_n"] if grid["best"] else None
    return {
        **describe(seed, request),
        "status": result.status,
        "message": result.message,
        "baseline_severity_n": None
        if result.baseline is None
        else result.baseline.contact_severity_n,
        "optimized_severity_n": optimized,
        "design": result.design.to_dict(),
        "designs_simulated": result.work.designs,
        "optimizer_wall_time_s": result.wall_time_s,
        "grid": grid,
        **versus(optimized, best),
        "wall_time_ratio": result.wall_time_s / grid["wall_time_s"],
    }


def describe(seed: int, request: OptimizeRequest) -> dict:
    """The seed, its set and the request's shape: hole (in), stabilizers, variables."""
    v = request.variables
    return {
        "seed": seed,
        "set": set_of(seed),
        "hole_in": round(request.case.wellbore.hole_diameter_m / IN, 3),
        "stabilizers": sum(c.kind == "stabilizer" for c in request.case.string),
        "variables": [k for k in ("shock_sub_stiffness_n_m", "vard_frequency_hz") if getattr(v, k)]
        + [f"stabilizer {s.stabilizer}" for s in v.stabilizer_positions_m],
    }


def summary(rows: list[dict]) -> dict:
    """Per set: the median severity ratio, the fraction within TOLERANCE of the grid's
    best, the median wall-time ratio, and the `optimal` and the `converged` designs the
    grid beats by more."""
    out = {}
    for name in dict.fromkeys(r["set"] for r in rows):
        members = [r for r in rows if r["set"] == name]
        compared = [r for r in members if r["within_tolerance"] is not None]
        ratios = [r["ratio"] for r in compared if r["ratio"] is not None]
        out[name] = {
            "requests": len(members),
            "compared": len(compared),
            "median_ratio": statistics.median(ratios) if ratios else None,
            "within_tolerance": sum(r["within_tolerance"] for r in compared) / len(compared)
            if compared
            else None,
            "median_wall_time_ratio": statistics.median(r["wall_time_ratio"] for r in members),
            **{
                f"{status}_beaten": sum(
                    r["status"] == status and not r["within_tolerance"] for r in compared
                )
                for status in ("optimal", "converged")
            },
        }
    return out


HEADER = (
    "| seed | set | hole in | stabilizers | variables | baseline N | optimizer N | status "
    "| designs | optimizer s | grid feasible / size | grid best N | grid s | severity ratio "
    "| wall-time ratio |\n" + "|" + "---|" * 15
)
SET_HEADER = (
    "| set | requests | compared | median ratio | within 2 % | median wall-time ratio "
    "| optimal, grid better by > 2 % | converged, grid better by > 2 % |\n" + "|" + "---|" * 8
)


def _num(value, fmt: str) -> str:
    return "-" if value is None else format(value, fmt)


def table_row(r: dict) -> str:
    """One request's comparison as a row of HEADER."""
    g = r["grid"]
    best = g["best"]["severity_n"] if g["best"] else None
    return (
        f"| {r['seed']} | {r['set']} | {r['hole_in']} | {r['stabilizers']} | "
        f"{', '.join(r['variables'])} | {_num(r['baseline_severity_n'], '.0f')} | "
        f"{_num(r['optimized_severity_n'], '.1f')} | {r['status']} | "
        f"{r['designs_simulated']} | {r['optimizer_wall_time_s']:.0f} | "
        f"{g['feasible']} / {g['size']} | {_num(best, '.1f')} | {g['wall_time_s']:.0f} | "
        f"{_num(r['ratio'], '.3f')} | {r['wall_time_ratio']:.2f} |"
    )


def table(rows: list[dict], sets: dict) -> str:
    """The comparison as Markdown: a row per request, then a row per set."""
    lines = [HEADER, *map(table_row, rows), "", SET_HEADER]
    for name, s in sets.items():
        within = s["within_tolerance"]
        lines.append(
            f"| {name} | {s['requests']} | {s['compared']} | {_num(s['median_ratio'], '.3f')} "
            f"| {'-' if within is None else f'{100 * within:.0f} %'} "
            f"| {s['median_wall_time_ratio']:.2f} | {s['optimal_beaten']} "
            f"| {s.get('converged_beaten', '-')} |"
        )
    return "\n".join(lines)


def write_requests(folder: Path, seeds: list[int]) -> None:
    """Each seed's request, drawn, as folder/<set>/seed-NNNN.json."""
    for seed in seeds:
        path = request_path(folder, seed)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(population_request(seed), indent=2) + "\n")


def run(seeds: list[int], points: int, grid_only: bool, cache: Path, workers: int) -> dict:
    """The comparison of every seed (or its grid alone), a table row printed as each ends."""
    rows = []
    with LocalPool(workers, initializer=worker_initializer()) as pool:
        for seed in seeds:
            if grid_only:
                grid = grid_evaluation(request_of(seed), cache_file(cache, seed), points, pool)
                rows.append({"seed": seed, "set": set_of(seed), "grid": grid})
                shown = {k: v for k, v in grid.items() if k != "points"}
                print(f"seed {seed}: {json.dumps(shown)}", flush=True)
            else:
                rows.append(compare(seed, points, pool, cache))
                print(table_row(rows[-1]), flush=True)
    return {"rows": rows} if grid_only else {"rows": rows, "sets": summary(rows)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--set", choices=[*SETS, "all"], default="all")
    parser.add_argument("--seeds", nargs="+", type=int, help="these seeds instead of a set")
    parser.add_argument("--points", type=int, default=5, help="grid values per variable")
    parser.add_argument("--grid-only", action="store_true", help="fill the cache only")
    parser.add_argument("--cache", type=Path, default=CACHE, help="the cache's folder")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="processes")
    parser.add_argument(
        "--write-requests", type=Path, metavar="DIR", help="write the requests, run nothing"
    )
    parser.add_argument(
        "--from", dest="saved", type=Path, metavar="FILE", help="the table of a saved -o FILE"
    )
    parser.add_argument("-o", "--output", type=Path, help="write the comparison as JSON")
    args = parser.parse_args()
    seeds = args.seeds or (DEVELOPMENT + HELD_OUT if args.set == "all" else SETS[args.set])
    if args.write_requests:
        write_requests(args.write_requests, seeds)
        return
    if args.saved:
        rows = json.loads(args.saved.read_text())["rows"]
        output = {"rows": rows, "sets": summary(rows)}
    else:
        output = run(seeds, args.points, args.grid_only, args.cache, args.workers)
    if "sets" in output:
        print(table(output["rows"], output["sets"]))
    if args.output:
        args.output.write_text(json.dumps(output, indent=2))


if __name__ == "__main__":
    main()

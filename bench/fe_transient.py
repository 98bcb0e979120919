"""Independent nonlinear lateral transient of a case with the FE reference model (``reference``).

An independent check of MODEL.md's "Reference figures for the shared case" (transient, 10 s)
and, in an inclined hole, of "Directional wells" (the 10 s transient at 30 degrees from the
resting state). The model is ``reference.transient`` (its docstrings state the physics):
both lateral planes of the BHA from the bit to the top stabilizer's centre, Hermite beam
elements (``reference.beam``), mud damping, the eccentric rotating load, the lateral
gravity load, Hertzian wall contact at stations (by default every FE node off the bit and
the stabilizers, or ``n`` per span at the project's placement), the static state of the
same model and station set (``reference.static.solve_static``, the solver of
``reference.static_state``), the initial displacement, implicit Newmark (average
acceleration). The driving torque coupling of the planes is off by default (``--torque``).

Outputs per span over the analysis window (default: second half of the duration), sampled
every step (``reference.transient.record``): largest radial displacement, mean, peak and
10 ms peak force, largest single-station force, contact time fraction, impacts, static
force and sag, vibration severity; overall contact severity, static force and vibration
severity. Also: the one-plane natural frequencies without wall contact, mud-only modal
damping ratios and the steady linear frequency response radius per span at the rotary
speed (``reference.transient.linear``); in an inclined hole, the static state against
``reference.static_state``.

Runs (``--runs``): base (0.1 m, 1 ms, every node), dt0.5ms, mesh0.2, st24 (24 stations per
span), linear (contact off, from the contact-free static state), linear40 (contact off,
40 s, window 30-40 s: compare with the frequency response), long40 (contact on, 40 s,
window 20-40 s; not in the default set); ``--stations N ...`` adds runs stN (0.1 m, 1 ms,
N stations per span). ``--inclination DEG`` overrides the case's inclination;
``--unexcited`` removes every excitation (VARD force 0, no mass eccentricity, no initial
displacement: the state must then stay static to round-off).

Run from the repository root: ``.venv/bin/python bench/fe_transient.py`` (``--help``) or
``.venv/bin/python -m bench.fe_transient``, e.g. ``--runs base st24 --inclination 30``.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from reference import static_lateral_frequencies, static_state  # noqa: E402
from reference.transient import (  # noqa: E402
    build,
    linear_checks,
    model_static_state,
    prepare_case,
    simulate,
)

CASE = ROOT / "examples" / "cases" / "vertical-12in-vard.json"

# MODEL.md "Reference figures for the shared case" (transient, 10 s), per span 0..3.
MODEL_MD = {
    "lateral_hz": [0.5558, 0.8771, 2.0614, 2.6047],
    "max_r_mm": [1.6, 6.4, None, 39.0],
    "span2": {"fraction": 0.39, "mean_n": 1500.0, "peak_n": (8000.0, 9000.0)},
}
# MODEL.md "Directional wells", the shared case at 30 degrees (static, and a 10 s transient).
MODEL_MD_30DEG = {
    "resting_spans": [2, 3],
    "resting_wall_force_n": 18.1e3,
    "mean_force_n": {2: 7.8e3, 3: 10.6e3},
    "contact_severity_n": 18.4e3,
    "lateral_hz_static": [2.41, 3.31, 3.73, 4.10],
}


# --------------------------------------------------------------------------- report


def _static_check(case: dict, model: dict) -> list[str]:
    """The model's static state (its stations) against ``reference.static_state``'s."""
    mine = model_static_state(model)
    ref = static_state(case, model["mesh_m"], planes=2)
    nf = model["nf"]
    sag = -(model["node_rows"] @ mine["x"][:nf])
    out = [
        f"static state (bench, {len(model['st_clear'])} stations, "
        f"{mine['iterations']} Newton its) vs reference.static_state:"
    ]
    for j, sp_ref in enumerate(ref["spans"]):
        in_j = model["node_span"] == j
        force = float(mine["F"][model["st_span"] == j].sum())
        out.append(
            f"  span {j}: sag {max(0.0, sag[in_j].max()) * 1e3:.3f} mm "
            f"(ref {sp_ref['max_sag_m'] * 1e3:.3f}), resting force {force:.1f} N "
            f"(ref {sp_ref['resting_wall_force_n']:.1f})"
        )
    out.append(
        f"  resting wall force {float(mine['F'].sum()):.1f} N (ref "
        f"{ref['resting_wall_force_n']:.1f}); reference lateral f about the "
        "resting state (Hz): v plane "
        + ", ".join(f"{f:.3f}" for f in static_lateral_frequencies(case, 0.1, 4, "v"))
        + "; w plane "
        + ", ".join(f"{f:.3f}" for f in static_lateral_frequencies(case, 0.1, 4, "w"))
    )
    if float(case["wellbore"].get("inclination_deg", 0.0)) == 30.0:
        r30 = MODEL_MD_30DEG
        out.append(
            f"  MODEL.md at 30 deg: spans {r30['resting_spans']} rest, "
            f"{r30['resting_wall_force_n'] / 1e3:.1f} kN in all; lowest lateral f about the "
            "resting state " + ", ".join(f"{f:.2f}" for f in r30["lateral_hz_static"]) + " Hz "
            "(the v plane's, at a 0.2 m mesh: tests/reference/test_fe_reference.py)"
        )
    return out


def _fmt_run(name: str, res: dict) -> list[str]:
    out = [
        f"{name}: inclination {res['inclination_deg']:g} deg, "
        f"mesh {res['mesh_m']} m, dt {res['dt_s'] * 1e3:g} ms, {res['stations']} "
        f"stations, {res['dofs']} DOFs, {res['wall_s']:.1f} s wall, "
        f"window {res['window_s'][0]:g}-{res['window_s'][1]:g} s, "
        f"{res['contact_steps']} contact steps, {res['newton_iterations']} Newton its "
        f"({res['newton_failures']} unconverged), "
        f"<= {res['max_active_stations']} stations in contact at once"
    ]
    out.append(
        "  span  s0-s1 (m)     max r (mm)  mean F (N)  peak F (N)  peak 10ms (N)  "
        "peak stn F (N)  contact frac  impacts"
    )
    for s in res["spans"]:
        out.append(
            f"  {s['span']:>4}  {s['s0_m']:5.1f}-{s['s1_m']:5.1f}  {s['max_r_m'] * 1e3:10.2f}  "
            f"{s['mean_force_n']:10.1f}  {s['peak_force_n']:10.1f}  "
            f"{s['peak_force_10ms_mean_n']:13.1f}  "
            f"{s['peak_station_force_n']:14.1f}  {s['contact_time_fraction']:12.3f}  "
            f"{s['impact_count']:7d}"
        )
    out.append(f"  contact_severity_n = {res['contact_severity_n']:.1f}")
    if res["inclination_deg"] != 0.0:
        out.append(
            f"  static state: {res['static_newton_iterations']} Newton its, residual "
            f"{res['static_residual_n']:.2e} N"
        )
        out.append(
            "  span  static sag (mm)  stations on  static F (N)  vib. severity (N)  "
            "max dyn. r (mm)  impacts after start"
        )
        for s in res["spans"]:
            out.append(
                f"  {s['span']:>4}  {s['static_max_sag_m'] * 1e3:15.2f}  "
                f"{s['static_stations_in_contact']:11d}  {s['static_force_n']:12.1f}  "
                f"{s['vibration_severity_n']:17.1f}  {s['max_r_dynamic_m'] * 1e3:15.2f}  "
                f"{s['impacts_after_window_start']:19d}"
            )
    out.append(
        f"  static_force_n = {res['static_force_n']:.1f}, "
        f"vibration_severity_n = {res['vibration_severity_n']:.1f}"
    )
    return out


RUNS = {
    # name: (mesh_m, dt_s, stations_per_span, contact, duration_s, window_start_s); None: case
    "base": (0.1, 1e-3, None, True, None, None),
    "dt0.5ms": (0.1, 5e-4, None, True, None, None),
    "mesh0.2": (0.2, 1e-3, None, True, None, None),
    "st24": (0.1, 1e-3, 24, True, None, None),
    "linear": (0.1, 1e-3, None, False, None, None),
    "linear40": (0.1, 1e-3, None, False, 40.0, 30.0),
    "long40": (0.1, 1e-3, None, True, 40.0, 20.0),
}
DEFAULT_RUNS = ["base", "dt0.5ms", "mesh0.2", "st24", "linear", "linear40"]


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--case", type=Path, default=CASE)
    parser.add_argument("--runs", nargs="*", default=DEFAULT_RUNS, choices=list(RUNS))
    parser.add_argument("--torque", action="store_true", help="couple the planes by T_b")
    parser.add_argument("--duration", type=float, default=None, help="override every run's")
    parser.add_argument("--json", type=Path, default=None, help="write all results here")
    parser.add_argument(
        "--inclination",
        type=float,
        default=None,
        metavar="DEG",
        help="hole inclination (deg), overriding the case's wellbore.inclination_deg",
    )
    parser.add_argument(
        "--unexcited",
        action="store_true",
        help="no excitation: VARD force 0, no mass eccentricity, no initial displacement",
    )
    parser.add_argument(
        "--stations",
        type=int,
        nargs="*",
        default=[],
        metavar="N",
        help="extra runs stN: mesh 0.1 m, 1 ms, N contact stations per span",
    )
    return parser


def _linear_lines(case: dict, chk: dict, torque: bool, unexcited: bool) -> list[str]:
    """The header: the case, the contact-free frequencies, damping and steady response."""
    alpha_deg = float(case["wellbore"].get("inclination_deg", 0.0))
    lines = [
        f"case {case['name']}, inclination {alpha_deg:g} deg, "
        f"torque coupling {'on' if torque else 'off'}"
        + (", unexcited (no VARD force, eccentricity, initial displacement)" if unexcited else "")
    ]
    lines.append(
        "lateral f (Hz, one plane, torque off, mesh 0.1 m): "
        + ", ".join(f"{f:.4f}" for f in chk["lateral_hz"])
        + ("   MODEL.md: " if alpha_deg == 0.0 else "   (no wall contact; MODEL.md vertical: ")
        + ", ".join(f"{f:.4f}" for f in MODEL_MD["lateral_hz"])
        + ("" if alpha_deg == 0.0 else ")")
    )
    lines.append("modal damping ratio (mud c only): " + ", ".join(f"{z:.4f}" for z in chk["zeta"]))
    lines.append(
        f"rotary frequency {chk['rotary_hz']:.4f} Hz; steady linear response (no contact) "
        "max radius per span (mm): " + ", ".join(f"{a * 1e3:.2f}" for a in chk["frf_amp_m"])
    )
    return lines


def _model_md_line(alpha_deg: float) -> str | None:
    """MODEL.md's transient figures to compare with (vertical and 30 degrees)."""
    if alpha_deg == 0.0:
        ref = MODEL_MD["span2"]
        return (
            f"MODEL.md: span 2 only, contact ~{ref['fraction']:.0%}, mean ~{ref['mean_n']:.0f} "
            f"N, peak {ref['peak_n'][0]:.0f}-{ref['peak_n'][1]:.0f} N; max r spans 0,1,3 ~ "
            + ", ".join(f"{r:g}" for r in MODEL_MD["max_r_mm"] if r is not None)
            + " mm; clearance 54 mm"
        )
    if alpha_deg == 30.0:
        r30 = MODEL_MD_30DEG
        return (
            "MODEL.md at 30 deg (10 s, every node): spans 2 and 3 on the wall, mean force "
            + ", ".join(f"{v / 1e3:.1f}" for v in r30["mean_force_n"].values())
            + f" kN, contact_severity_n ~{r30['contact_severity_n'] / 1e3:.1f} kN of which "
            f"{r30['resting_wall_force_n'] / 1e3:.1f} kN resting; spans 0 and 1 clear"
        )
    return None


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    case = prepare_case(json.loads(args.case.read_text()), args.inclination, args.unexcited)
    alpha_deg = float(case["wellbore"].get("inclination_deg", 0.0))
    runs = dict(RUNS)
    for n in args.stations:
        runs[f"st{n}"] = (0.1, 1e-3, n, True, None, None)

    base = build(case, 0.1, args.torque)
    chk = linear_checks(base)
    lines = _linear_lines(case, chk, args.torque, args.unexcited)
    results: dict[str, dict] = {
        "linear_checks": {k: np.asarray(v).tolist() for k, v in chk.items()}
    }
    if alpha_deg != 0.0:
        lines.extend(_static_check(case, base))

    models: dict[tuple, dict] = {(0.1, None): base}
    for name in list(args.runs) + [f"st{n}" for n in args.stations]:
        mesh, dt, per_span, contact, duration, start = runs[name]
        duration = args.duration if args.duration is not None else duration
        key = (mesh, per_span)
        if key not in models:
            models[key] = build(case, mesh, args.torque, per_span)
        res = simulate(models[key], dt, duration, start, contact)
        results[name] = res
        lines.extend(_fmt_run(name + ("" if contact else " (contact off)"), res))
        print("\n".join(lines), flush=True)
        lines = []
    if lines:
        print("\n".join(lines))
    if not args.unexcited and (line := _model_md_line(alpha_deg)) is not None:
        print(line)
    if args.json:
        for res in results.values():
            res.pop("series", None)
        args.json.write_text(json.dumps(results, indent=2, default=float))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

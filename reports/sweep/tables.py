"""The sweep report's tables: grid, distributions, points, statistics and work."""

from __future__ import annotations

from reports.sweep.grid import shown
from reports.sweep.source import SAFE_SEVERITY_N, Sweep, point_safe, simulated
from reports.tables import Table
from reports.units import label, number, percent, scale, unit

MANY_POINTS = 200  # more points than this: the table lists a selection
WORST, SAFE_LISTED, UNUSABLE_LISTED = 50, 100, 20


def grid_table(sweep: Sweep) -> Table:
    rows = [
        (label(n), unit(n) or "–", str(len(v)), ", ".join(number(x * scale(n)) for x in v))
        for n, v in sweep.axes.items()
    ]
    return Table(
        "tab-sweep-grid",
        "Grid: the swept inputs and their values (every combination is a grid point; the first "
        "input varies slowest)",
        ("input", "unit", "values", "values (in that unit)"),
        rows,
    )


def _parameters(name: str, d: dict) -> str:
    if d["kind"] == "uniform":
        return f"from {shown(name, d['min'])} to {shown(name, d['max'])}"
    return f"mean {shown(name, d['mean'])}, standard deviation {shown(name, d['std'])}"


def distributions_table(sweep: Sweep) -> Table:
    samples = sweep.samples or {}
    rows = [
        (label(n), str(d["kind"]), _parameters(n, d))
        for n, d in (samples.get("distributions") or {}).items()
        if d is not None
    ]
    caption = "Monte Carlo sample: the uncertain inputs and their distributions"
    if samples:
        caption += f" ({samples['count']} samples at each grid point, seed {samples.get('seed')})"
    return Table("tab-sweep-distributions", caption, ("input", "distribution", "parameters"), rows)


def _binding(point: dict) -> tuple[str, str]:
    m = point.get("binding_margin")
    if not m:
        return "–", "–"
    words = f"{m['mode']} vs {m['excitation']}: {percent(m['margin'])}"
    return words + f" (required {percent(m['required'])})", "met" if m["satisfied"] else "NOT MET"


def _status(point: dict) -> str:
    status = str(point["status"])
    if point.get("success"):
        return status
    return f"{status}: {point.get('error') or ''}".rstrip(": ")


def _selection(sweep: Sweep) -> tuple[list[int], str]:
    """Indices of the points listed, and the caption's note on a selection."""
    points = sweep.points
    every = list(range(len(points)))
    if len(points) <= MANY_POINTS:
        return every, ""
    ran = [i for i in every if simulated(points[i])]
    worst = sorted(ran, key=lambda i: -points[i][sweep.measure.key])[:WORST]
    safe = [i for i in every if point_safe(points[i], sweep.measure)][:SAFE_LISTED]
    unusable = [i for i in every if not simulated(points[i])][:UNUSABLE_LISTED]
    chosen = sorted(set(worst) | set(safe) | set(unusable))
    note = (
        f"; {len(chosen)} of {len(points)} points listed: the {len(worst)} worst, "
        f"{'the first ' if len(safe) == SAFE_LISTED else ''}{len(safe)} safe and "
        f"{'the first ' if len(unusable) == UNUSABLE_LISTED else ''}{len(unusable)} invalid or "
        "failed; the rest are in the JSON document"
    )
    return chosen, note


def _side_force(point: dict) -> str:
    """The static bit side force (kN, + toward the high side) of a simulated point."""
    force = point.get("bit_side_force_n") if simulated(point) else None
    return number(None if force is None else force / 1e3)


def points_table(sweep: Sweep) -> Table:
    """Every point (or a selection of a large sweep): inputs, severity, binding margin; in an
    inclined hole the vibration severity and the static bit side force."""
    names = list(dict.fromkeys([*sweep.inputs, *sweep.sampled_inputs]))
    chosen, note = _selection(sweep)
    measure, inclined = sweep.measure, sweep.shows_vibration
    rows, flagged = [], set()
    for row, i in enumerate(chosen):
        p = sweep.points[i]
        inputs = [number(p["inputs"][n] * scale(n)) if n in p["inputs"] else "–" for n in names]
        severity = number(p[measure.key]) if simulated(p) else "–"
        side = [_side_force(p)] if inclined else []
        binding, met = _binding(p)
        safe = "yes" if point_safe(p, measure) else "no"
        rows.append((str(i), *inputs, severity, *side, binding, met, safe, _status(p)))
        if not p.get("success"):
            flagged.add(row)
    heads = [label(n) + (f" ({unit(n)})" if unit(n) else "") for n in names]
    heads += ["vibration severity (N)", "bit side force (kN)"] if inclined else ["severity (N)"]
    side_note = (
        " (the resting wall force of the inclined hole left out), the static bit side force "
        "(+ builds angle, − drops it)"
    )
    return Table(
        "tab-sweep-points",
        f"Points in the sweep's order: {measure.words}{side_note if inclined else ''}, "
        "the binding (smallest) resonance "
        f"margin, and whether the point is safe ({measure.free}, below {SAFE_SEVERITY_N:g} N, "
        f"with every margin met); invalid or failed points highlighted{note}",
        ("#", *heads, "binding margin", "margins", "safe", "status"),
        rows,
        frozenset(flagged),
    )


def statistics_table(sweep: Sweep) -> Table:
    rows, flagged = [], set()
    for gp in sweep.grid_points:
        s = gp.statistics
        where = "; ".join(f"{label(n)} {shown(n, v)}" for n, v in gp.inputs.items()) or "all"
        values = (number(s.get(k)) for k in ("mean_n", "p50_n", "p90_n", "worst_n"))
        rows.append(
            (str(gp.index), where, number(s.get("count")), number(s.get("failed")), *values)
        )
        if not s.get("count"):
            flagged.add(gp.index)
    return Table(
        "tab-sweep-statistics",
        f"{sweep.measure.words.capitalize()} over the samples of each grid point (of the "
        "samples that simulated; none simulated highlighted)",
        (
            "grid point",
            "inputs",
            "simulated",
            "invalid or failed",
            "mean (N)",
            "p50 (N)",
            "p90 (N)",
            "worst (N)",
        ),
        rows,
        frozenset(flagged),
    )


def work_table(sweep: Sweep) -> Table:
    work = sweep.work
    wall = work.get("wall_time_s")
    count = work.get("points", len(sweep.points))
    rate = count / wall if wall else None
    builds = sum(float(p.get("build_s") or 0.0) for p in sweep.points)
    rows = [
        ("points", number(count)),
        ("invalid or failed", number(work.get("invalid_or_failed"))),
        ("executor", str(work.get("executor", "–"))),
        ("workers", number(work.get("workers"))),
        ("wall time", "–" if wall is None else f"{number(wall)} s"),
        ("points per second", number(rate)),
        ("model build time, summed over points", f"{number(builds)} s"),
    ]
    return Table("tab-sweep-work", "Work: how the sweep ran", ("quantity", "value"), rows)

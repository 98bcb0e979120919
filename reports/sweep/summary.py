"""The sweep report's opening sentences: what was swept, what ran, contact (vibration in an
inclined hole), the directional tendency, margins, the safe window in words, the sample's
statistics and the work."""

from __future__ import annotations

from collections import Counter

from reports.source import HOLD_N, tendency
from reports.summary import Point
from reports.sweep.grid import shown
from reports.sweep.source import SAFE_SEVERITY_N, GridPoint, Sweep, simulated
from reports.units import label, number, percent, scale, unit

MAX_GROUPS = 8  # rows of the safe window named one by one


def _range(name: str, values: list[float]) -> str:
    lo, hi = min(values), max(values)
    text = number(lo * scale(name)) + ("" if lo == hi else f"–{number(hi * scale(name))}")
    return text + (f" {unit(name)}" if unit(name) else "")


def _what(sweep: Sweep) -> Point:
    parts = [f"{label(n)} {len(set(v))} values ({_range(n, v)})" for n, v in sweep.axes.items()]
    text = f"Sweep of {len(sweep.points)} points"
    if parts and sweep.samples:
        text += f" over {len(sweep.grid_points)} grid points: " + " × ".join(parts)
    elif parts:
        text = f"Sweep of {len(sweep.points)} grid points: " + " × ".join(parts)
    if sweep.samples:
        drawn = ", ".join(
            f"{label(n)} ({d['kind']})" for n, d in sweep.samples["distributions"].items() if d
        )
        at = " at each grid point" if sweep.axes else ""
        text += f"{';' if parts else ':'} {sweep.per_grid_point} Monte Carlo samples{at} of {drawn}"
    return Point(text + ".")


def _ran(sweep: Sweep) -> Point:
    points = sweep.points
    invalid = [p for p in points if p["status"] == "invalid"]
    failed = [p for p in points if p["status"] != "invalid" and not simulated(p)]
    if not invalid and not failed:
        return Point(f"All {len(points)} points simulated.", "good")
    errors = list(dict.fromkeys(str(p.get("error") or p["status"]) for p in invalid + failed))
    why = "; ".join(errors[:2]) + (
        f"; and {len(errors) - 2} other reasons" if len(errors) > 2 else ""
    )
    if len(invalid) + len(failed) == len(points):
        return Point(
            f"All {len(points)} points are invalid or failed, so there is no {sweep.measure.words} "
            f"to map or summarise ({why}).",
            "bad",
        )
    verb = "is" if len(invalid) == 1 else "are"
    parts = [f"{len(invalid)} {verb} invalid (not simulated)"] if invalid else []
    parts += [f"{len(failed)} failed"] if failed else []
    return Point(
        f"Of {len(points)} points, {' and '.join(parts)} ({why}); they are hatched in the map.",
        "bad",
    )


def _at(point: dict) -> str:
    return ", ".join(f"{label(n)} {shown(n, v)}" for n, v in point["inputs"].items())


def _contact(sweep: Sweep) -> Point | None:
    ran, measure = sweep.simulated, sweep.measure
    if not ran:
        return None
    worst = max(ran, key=lambda p: p[measure.key])
    free = sum(p[measure.key] < SAFE_SEVERITY_N for p in ran)
    if worst[measure.key] < SAFE_SEVERITY_N:
        return Point(f"All {len(ran)} simulated points are {measure.free}.", "good")
    return Point(
        f"{free} of {len(ran)} simulated points are {measure.rule()}; the worst, "
        f"{number(worst[measure.key])} N, is at {_at(worst)}.",
        "bad" if free == 0 else "note",
    )


def _tendency(sweep: Sweep) -> Point | None:
    """The static bit side force over the points of an inclined sweep, and its tendency."""
    ran = [p for p in sweep.simulated if p.get("bit_side_force_n") is not None]
    if not sweep.shows_vibration or not ran:
        return None
    low = min(ran, key=lambda p: p["bit_side_force_n"])
    high = max(ran, key=lambda p: p["bit_side_force_n"])
    counts = Counter(tendency(p["bit_side_force_n"]) for p in ran).most_common()
    each = ", ".join(f"{word} at {_count(n, 'point')}" for word, n in counts)
    return Point(
        f"Directional tendency of the {len(ran)} simulated points: {each}. The static bit side "
        f"force (+ builds angle, − drops it; hold within ±{number(HOLD_N / 1e3)} kN) ranges "
        f"from {number(low['bit_side_force_n'] / 1e3)} kN ({_at(low)}) to "
        f"{number(high['bit_side_force_n'] / 1e3)} kN ({_at(high)})."
    )


def _margins(sweep: Sweep) -> Point | None:
    ran = [p for p in sweep.points if "resonance_satisfied" in p]
    if not ran:
        return None
    met = sum(p["resonance_satisfied"] is True for p in ran)
    text = (
        f"Every resonance margin (required {percent(sweep.required_margin)}) is met at {met} of "
        f"{len(ran)} points"
    )
    binding = Counter(
        f"{p['binding_margin']['mode']} against {p['binding_margin']['excitation']}"
        for p in ran
        if not p["resonance_satisfied"] and p.get("binding_margin")
    )
    if binding:
        name, count = binding.most_common(1)[0]
        text += f"; the margin binding most often where one is not met: {name} "
        text += f"({_count(count, 'point')})"
    return Point(text + ".", "good" if met == len(ran) else "bad" if met == 0 else "note")


def _runs(name: str, values: set[float], sweep: Sweep) -> str:
    """Safe values of one input as runs of neighbouring grid values: '22–34, 70 rpm'."""
    order = sorted(set(sweep.axes[name]))
    runs, current = [], []
    for v in order:
        if v in values:
            current.append(v)
        elif current:
            runs.append(current)
            current = []
    if current:
        runs.append(current)
    text = ", ".join(_range(name, r).removesuffix(f" {unit(name)}") for r in runs)
    return text + (f" {unit(name)}" if unit(name) else "")


def _where(sweep: Sweep, rest: list[str], keys: list[tuple]) -> str:
    """The rows (values of the other inputs) a run of safe values lies in, in words."""
    if not rest:
        return ""
    if len(rest) == 1:
        return f" at {label(rest[0])} {_runs(rest[0], {k[0] for k in keys}, sweep)}"
    rows = [
        ", ".join(f"{label(n)} {shown(n, v)}" for n, v in zip(rest, k, strict=True)) for k in keys
    ]
    return " at " + " or ".join(rows)


def _window(sweep: Sweep) -> Point | None:
    if not sweep.axes:
        return None
    safe = [gp for gp in sweep.grid_points if gp.safe]
    rule = sweep.measure.rule()
    rule += " at every sample, with" if sweep.samples else " with"
    rule += " every resonance margin met"
    if not safe:
        return Point(f"No safe window: no grid point is {rule}.", "bad")
    first, rest = sweep.inputs[0], sweep.inputs[1:]
    rows: dict[tuple, set[float]] = {}
    for gp in safe:
        rows.setdefault(tuple(gp.inputs[n] for n in rest), set()).add(gp.inputs[first])
    runs: dict[str, list[tuple]] = {}  # rows with the same safe values of the first input
    for key, values in rows.items():
        runs.setdefault(_runs(first, values, sweep), []).append(key)
    words = [
        f"{label(first)} {text}{_where(sweep, rest, keys)}"
        for text, keys in list(runs.items())[:MAX_GROUPS]
    ]
    more = len(runs) - MAX_GROUPS
    text = "; ".join(words) + (f"; and {more} more (see the map)" if more > 0 else "")
    overall = ", ".join(_range(n, [gp.inputs[n] for gp in safe]) for n in sweep.inputs)
    return Point(
        f"Safe window: {len(safe)} of {len(sweep.grid_points)} grid points are {rule}: {text} "
        f"(overall {overall}).",
        "good",
    )


def _statistics(sweep: Sweep) -> Point | None:
    if not sweep.samples:
        return None
    stats = [gp for gp in sweep.grid_points if gp.statistics.get("count")]
    if not stats:
        return None
    if not sweep.axes:
        s = stats[0].statistics
        values = ", ".join(
            f"{w} {number(s[k])} N"
            for k, w in (
                ("mean_n", "mean"),
                ("p50_n", "p50"),
                ("p90_n", "p90"),
                ("worst_n", "worst"),
            )
        )
        words = sweep.measure.words.capitalize()
        return Point(f"{words} over the {s['count']} simulated samples: {values}.")

    def where(gp: GridPoint) -> str:
        return ", ".join(f"{label(n)} {shown(n, v)}" for n, v in gp.inputs.items())

    low = min(stats, key=lambda gp: gp.statistics["p90_n"])
    high = max(stats, key=lambda gp: gp.statistics["p90_n"])
    words = sweep.measure.words
    if low.statistics["p90_n"] == high.statistics["p90_n"]:
        return Point(
            f"The p90 {words} over the samples is {number(low.statistics['p90_n'])} N "
            f"at each of the {len(stats)} grid points with simulated samples."
        )
    return Point(
        f"The p90 {words} over the samples ranges from {number(low.statistics['p90_n'])}"
        f" N ({where(low)}) to {number(high.statistics['p90_n'])} N ({where(high)}); the worst "
        f"single sample is {number(max(gp.statistics['worst_n'] for gp in stats))} N."
    )


def _work(sweep: Sweep) -> Point:
    work = sweep.work
    wall, workers = work.get("wall_time_s"), work.get("workers")
    rate = f" ({number(work.get('points', 0) / wall, 3)} points/s)" if wall else ""
    return Point(
        f"{number(work.get('points'))} points in {number(wall)} s on the "
        f"{work.get('executor', '–')} executor with {_count(workers, 'worker')}{rate}."
    )


def _count(n, word: str) -> str:
    return f"{number(n)} {word}{'' if n == 1 else 's'}"


def sweep_summary(sweep: Sweep) -> list[Point]:
    parts = [
        _what(sweep),
        _ran(sweep),
        _contact(sweep),
        _tendency(sweep),
        _margins(sweep),
        _window(sweep),
        _statistics(sweep),
        _work(sweep),
    ]
    return [p for p in parts if p is not None]

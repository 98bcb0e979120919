"""The report's opening summary in plain words: outcome, directional tendency, wall force,
contact, margins, bit force, change."""

from __future__ import annotations

from dataclasses import dataclass

from reports.source import HOLD_N, Run, Source, design_values, tendency
from reports.units import number, percent, shown


@dataclass(frozen=True)
class Point:
    """One summary sentence; `tone` is 'good', 'bad' or 'note' (how it is highlighted)."""

    text: str
    tone: str = "note"


def _who(run: Run) -> str:
    """The sentence opener naming the run ('' for the only run of a simulation report)."""
    return "" if run.label == "simulation" else f"{run.label.capitalize()}: "


def _outcome(run: Run) -> Point:
    if run.success:
        return Point(f"The {run.name} finished ({run.doc['status']}).", "good")
    return Point(
        f"The {run.name} failed ({run.doc['status']}: {run.doc.get('message', '')}). "
        "Its natural frequencies, mode shapes and resonance margins are reported; its response "
        "(contact, bit force, time histories, spectra) is not available.",
        "bad",
    )


def _tendency(run: Run) -> Point | None:
    """Build, hold or drop from the static bit side force (an inclined hole only)."""
    if not run.inclined:
        return None
    static = run.static
    force = float(static["supports"][0]["side_force_n"])
    return Point(
        f"{_who(run)}directional tendency at {number(float(static['inclination_deg']))}° "
        f"inclination: {tendency(force)}. The static bit side force is "
        f"{number(force / 1e3)} kN (positive toward the high side: build above "
        f"{number(HOLD_N / 1e3)} kN, drop below {number(-HOLD_N / 1e3)} kN, hold between); "
        f"the bit tilt is {shown('bit_tilt_rad', static['bit_tilt_rad'])} "
        f"(positive toward the high side)."
    )


def _wall_force(run: Run) -> Point | None:
    """The resting (static) wall force against the vibrating part (an inclined hole only)."""
    contact = run.doc.get("contact_severity_n")
    if not run.inclined or contact is None:
        return None
    static = run.static
    resting = [str(s["span"]) for s in static["spans"] if s["resting_wall_force_n"] > 0]
    text = f"{_who(run)}resting versus vibrating wall force: " + (
        f"{number(static['resting_wall_force_n'] / 1e3)} kN rests statically on the low side "
        f"(span{'s' if len(resting) > 1 else ''} {', '.join(resting)})"
        if resting
        else "no span rests on the wall statically"
    )
    vibration = run.doc.get("vibration_severity_n")
    if vibration is not None:
        text += (
            f"; the vibration severity (window mean of |F − F_static|, the wall force that "
            f"changes) is {number(vibration / 1e3)} kN"
        )
    total = number(contact / 1e3)
    return Point(
        f"{text}; the contact severity (window mean of the whole wall force) is {total} kN."
    )


def _contact(run: Run) -> Point | None:
    severity = run.doc.get("contact_severity_n")
    if severity is None:
        return None
    if severity == 0:
        return Point(
            f"{_who(run)}no wellbore contact in the analysis window (contact severity 0 N).",
            "good",
        )
    worst = max(run.contact, key=lambda c: c["mean_force_n"])
    share = worst["mean_force_n"] / severity
    return Point(
        f"{_who(run)}contact severity {number(severity)} N. The worst span is "
        f"span {worst['span']} ({worst['bottom_m']:.1f}–{worst['top_m']:.1f} m above the bit, "
        f"{percent(share)} of the severity): in contact {percent(worst['contact_time_fraction'])} "
        f"of the window, {worst['impact_count']} impacts, peak force "
        f"{number(worst['peak_force_n'] / 1e3)} kN.",
        "bad",
    )


def _margins(run: Run) -> Point | None:
    margins = run.margins
    if not margins:
        return None
    unmet = [m for m in margins if not m.satisfied]
    required = percent(run.required_margin)
    if not unmet:
        binding = min(margins, key=lambda m: m.margin)
        return Point(
            f"{_who(run)}all {len(margins)} resonance margins are met (required "
            f"{required}); the closest is {binding.mode_words} against "
            f"{binding.excitation.words} at {percent(binding.margin)}.",
            "good",
        )
    named = ", ".join(
        f"{m.mode_words} against {m.excitation.words} ({percent(m.margin)})" for m in unmet
    )
    return Point(
        f"{_who(run)}{len(unmet)} of {len(margins)} resonance margins are not met "
        f"(required {required}): {named}.",
        "bad",
    )


def _bit_force(run: Run) -> Point | None:
    bit = run.doc.get("bit_force")
    if not bit:
        return None
    at = bit.get("amplitude_frequency_hz")
    return Point(
        f"{_who(run)}dynamic bit force amplitude "
        f"{number(bit['dynamic_amplitude_n'] / 1e3)} kN"
        + (f" at {number(at)} Hz" if at else "")
        + f" (largest {number(bit['dynamic_peak_n'] / 1e3)} kN) on a static weight on bit of "
        f"{number(bit['weight_on_bit_n'] / 1e3)} kN."
    )


def _robust(opt: dict) -> list[Point]:
    """A robust design's statistic over its uncertainty sample, baseline against design."""
    statistic = (opt.get("objective") or {}).get("statistic")
    evaluations = opt.get("evaluations") or []
    if statistic in (None, "nominal") or not evaluations:
        return []
    chosen = next((e for e in evaluations if e.get("design") == opt.get("design")), None)
    before, after = evaluations[0].get("sample") or {}, (chosen or {}).get("sample") or {}
    if not before or not after:
        return []
    return [
        Point(
            f"Robust design, over {after.get('count')} samples of the uncertainty: contact "
            f"severity p90 {number(before.get('p90_n'))} N → {number(after.get('p90_n'))} N, "
            f"mean {number(before.get('mean_n'))} N → {number(after.get('mean_n'))} N, worst "
            f"{number(before.get('worst_n'))} N → {number(after.get('worst_n'))} N.",
            "good" if (after.get("p90_n") or 0) <= (before.get("p90_n") or 0) else "bad",
        )
    ]


def _optimization(source: Source) -> list[Point]:
    opt = source.optimization or {}
    status = str(opt.get("status"))
    points = [
        Point(
            f"Optimization status: {status} ({opt.get('message', '')}); "
            f"{len(opt.get('evaluations') or [])} designs simulated in full, "
            f"{number(opt.get('wall_time_s'))} s.",
            "good" if opt.get("success") else "bad",
        )
    ]
    before = source.baseline.doc.get("contact_severity_n")
    after = source.optimized.doc.get("contact_severity_n") if source.optimized else None
    if source.optimized is None:
        points.append(Point("The optimized design could not be simulated.", "bad"))
    elif before is not None and after is not None:
        change = f", a change of {percent((after - before) / before)}" if before else ""
        points.append(
            Point(
                f"Contact severity {number(before)} N (baseline) → {number(after)} N "
                f"(optimized){change}.",
                "good" if after <= before else "bad",
            )
        )
    points += _robust(opt)
    base = design_values(opt.get("baseline_design") or {})
    changes = []
    for key, (name, value, unit_key) in design_values(opt.get("design") or {}).items():
        was = shown(unit_key, base[key][1], source.units) if key in base else "–"
        changes.append(f"{name} {was} → {shown(unit_key, value, source.units)}")
    if changes:
        points.append(Point("Design: " + "; ".join(changes) + "."))
    request = source.request_margins
    unmet = [m for m in request if not m.satisfied]
    if request:
        text = (
            f"All {len(request)} resonance margins of the request are met at the optimized design"
            if not unmet
            else f"{len(unmet)} of {len(request)} resonance margins of the request are NOT met"
        )
        binding = min(request, key=lambda m: m.margin)
        text += f" (closest: {binding.mode_words} against {binding.excitation.words}, "
        text += f"{percent(binding.margin)}, required {percent(binding.required)})."
        points.append(Point(text, "bad" if unmet else "good"))
    return points


def summary(source: Source) -> list[Point]:
    """The opening sentences of the report."""
    points = _optimization(source) if source.kind == "optimization" else []
    for run in source.runs:
        points.append(_outcome(run))
        parts = (_tendency(run), _wall_force(run), _contact(run), _margins(run), _bit_force(run))
        for part in parts:
            if part is not None:
                points.append(part)
    return [Point(p.text[:1].upper() + p.text[1:], p.tone) for p in points]

"""Result documents written before the current result models, brought up to them.

Stored jobs and result files outlive the code that wrote them; the service's store and
`bha report` read them through `read_result`, which calls `upgrade` first. Each change of
a published result is undone here once, with what it changed:
- every result gained `kind` (simulation and optimization results had none): it is the
  stored job's kind, or, for a file, told by the keys every such document has;
- margins named their mode and excitation as text ('lateral 2', 'rotary x3', 'vard',
  'vard vs 2 x lateral'), now `family`, `mode` and `excitation: {kind, harmonic}`; the
  optimizer's margins had no excitation frequency, now taken from its case;
- simulations before inclined holes had no per-mode lateral list, per-span static force
  or vibration severity: in the vertical hole they were run in, one frequency per plane
  pair, no resting force, and the vibration severity equals the contact mean force;
- an optimization whose baseline could not be simulated held `{}` for it, now null.
"""

from __future__ import annotations

import copy
import re

JOB_KINDS = {"simulate": "simulation", "optimize": "optimization", "sweep": "sweep"}
_OPTIMIZATION_KEYS = ("design", "baseline_design", "baseline", "optimized", "evaluations")
_SIMULATION_KEYS = ("input", "natural_frequencies_hz", "resonance", "contact")
_EXCITATION = re.compile(r"rotary x(\d+)|(vard vs 2 x lateral)|(vard)")


def document_kind(doc: dict) -> str | None:
    """The kind of a document without `kind`: 'optimization', 'simulation', 'modes' or None."""
    if all(k in doc for k in _OPTIMIZATION_KEYS):
        return "optimization"
    if all(k in doc for k in _SIMULATION_KEYS):
        return "simulation"
    if "natural_frequencies_hz" in doc and "input" not in doc:
        return "modes"
    return None


def _excitation(label: str) -> dict:
    match = _EXCITATION.fullmatch(label)
    if match is None:
        return {"kind": label, "harmonic": None}  # refused by the model, naming the field
    if match[1]:
        return {"kind": "rotary", "harmonic": int(match[1])}
    return {"kind": "vard_parametric" if match[2] else "vard", "harmonic": None}


def _margin(m: dict, case: dict | None = None) -> dict:
    """A margin named by labels, structured (the excitation frequency from `case`)."""
    if not isinstance(m, dict) or not isinstance(m.get("mode"), str):
        return m
    family, _, number = m["mode"].partition(" ")
    out = {**m, "family": family, "mode": int(number) if number.isdigit() else number}
    if isinstance(m.get("excitation"), str):
        out["excitation"] = _excitation(m["excitation"])
    if "excitation_frequency_hz" not in out and case is not None:
        out["excitation_frequency_hz"] = _excitation_hz(out["excitation"], case)
    return out


def _excitation_hz(excitation: dict, case: dict) -> float | None:
    if excitation.get("kind") == "rotary":
        return excitation["harmonic"] * case["operation"]["rotary_speed_rpm"] / 60
    vard = [c for c in case.get("string", []) if c.get("kind") == "vard_tool"]
    return vard[0].get("frequency_hz") if vard else None


def _vertical_spans(doc: dict) -> None:
    """Spans of a document from before inclined holes: no resting force, and the
    vibration severity is the contact mean force."""
    for span in doc.get("contact") or []:
        if isinstance(span, dict) and "vibration_severity_n" not in span:
            span.setdefault("static_force_n", 0.0)
            span["vibration_severity_n"] = span.get("mean_force_n")


def _simulation(doc: dict) -> dict:
    freqs = doc.get("natural_frequencies_hz")
    if isinstance(freqs, dict) and "lateral_per_mode" not in freqs:
        freqs["lateral_per_mode"] = list(freqs.get("lateral", []))[0::2]
    resonance = doc.get("resonance")
    if isinstance(resonance, dict):
        resonance["margins"] = [_margin(m) for m in resonance.get("margins") or []]
        resonance["binding"] = _margin(resonance.get("binding"))
    _vertical_spans(doc)
    if "vibration_severity_n" not in doc:
        doc["vibration_severity_n"] = doc.get("contact_severity_n")
    return doc


def _optimization(doc: dict) -> dict:
    for key in ("baseline", "optimized"):
        run = doc.get(key)
        if isinstance(run, dict):
            doc[key] = _upgraded(run, "simulation") if run else None
    case = doc.get("case") if isinstance(doc.get("case"), dict) else None
    doc["margins"] = [_margin(m, case) for m in doc.get("margins") or []]
    diagnosis = doc.get("infeasibility")
    if isinstance(diagnosis, dict) and diagnosis.get("constraint") == "resonance_margin":
        doc["infeasibility"] = _margin(diagnosis)
    return doc


def _sweep(doc: dict) -> dict:
    for point in doc.get("points") or []:
        if isinstance(point, dict):
            point["binding_margin"] = _margin(point.get("binding_margin"))
            _vertical_spans(point)
    return doc


def _upgraded(doc: dict, kind: str) -> dict:
    doc.setdefault("kind", kind)
    if kind in ("simulation", "modes"):
        return _simulation(doc)
    if kind == "optimization":
        return _optimization(doc)
    return _sweep(doc) if kind == "sweep" else doc


def upgrade(doc, job_kind: str | None = None):
    """`doc` (not changed) as the current models read it; `job_kind` the stored job's kind
    (simulate, optimize, sweep) when it comes from the service's store."""
    if not isinstance(doc, dict):
        return doc
    kind = doc.get("kind") or JOB_KINDS.get(job_kind or "") or document_kind(doc)
    return doc if kind is None else _upgraded(copy.deepcopy(doc), kind)

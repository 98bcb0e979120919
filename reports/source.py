"""The result document a report is made from: which kind it is, and a checked view of it.

Two kinds here: a simulation result (`bha simulate`, model/results.py SimulationResult) and
an optimization result (`bha optimize`, optimizer/solve.py OptimizationResult), both as
plain dicts loaded from JSON; a sweep result (`bha sweep`) is read by reports/sweep/source.py
with the checks below. Only the parts a report reads are checked, each with a one-line
`ReportError` naming the field.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from numbers import Real

from reports.units import label

SIMULATION_KEYS = ("success", "status", "case", "input", "natural_frequencies_hz", "resonance")
STATIC_NUMBERS = ("inclination_deg", "bit_tilt_rad", "resting_wall_force_n", "hook_load_n")
HOLD_N = 500.0  # a bit side force smaller than this (N) holds the angle
OPTIMIZATION_KEYS = ("success", "status", "design", "baseline_design", "baseline", "optimized")


class ReportError(ValueError):
    """A document no report can be made from; str is one line."""

    def __init__(self, message: str) -> None:
        super().__init__(" ".join(str(message).split()))


@dataclass(frozen=True)
class Component:
    """One string component with its place: bottom and top height above the bit (m)."""

    index: int
    kind: str
    bottom_m: float
    top_m: float
    doc: dict

    @property
    def centre_m(self) -> float:
        return 0.5 * (self.bottom_m + self.top_m)


def rotary_orders(margins: list[dict]) -> set[int]:
    """The rotary harmonic orders k named by margins ('rotary x3' -> 3)."""
    return {int(k) for m in margins for k in re.findall(r"rotary x(\d+)", str(m.get("excitation")))}


def design_values(design: dict) -> dict[str, tuple[str, float, str]]:
    """A design document flattened: key -> (variable in words, SI value, field of its unit)."""
    out: dict[str, tuple[str, float, str]] = {}
    for key, value in design.items():
        if key == "stabilizer_positions_m":
            for item in value:
                name = f"stabilizer {item['stabilizer']} centre height"
                out[f"stabilizer {item['stabilizer']}"] = (
                    name,
                    float(item["position_m"]),
                    "position_m",
                )
        else:
            out[key] = (label(key), float(value), key)
    return out


def tendency(bit_side_force_n: float) -> str:
    """'build', 'hold' or 'drop' from the static bit side force (N, + toward the high side)."""
    if abs(bit_side_force_n) < HOLD_N:
        return "hold"
    return "build" if bit_side_force_n > 0 else "drop"


def components(case: dict) -> list[Component]:
    """The case's string with each component's bottom and top height above the bit (m)."""
    out, bottom = [], 0.0
    for i, comp in enumerate(case["string"]):
        top = bottom + float(comp["length_m"])
        out.append(Component(i, comp["kind"], bottom, top, comp))
        bottom = top
    return out


@dataclass(frozen=True)
class Run:
    """One simulation result (a whole `bha simulate` document) and what is derived from it."""

    label: str  # "simulation", "baseline" or "optimized"
    doc: dict

    @property
    def name(self) -> str:
        """'simulation', 'baseline simulation' or 'optimized simulation'."""
        return "simulation" if self.label == "simulation" else f"{self.label} simulation"

    @property
    def case(self) -> dict:
        return self.doc["input"]

    @property
    def success(self) -> bool:
        return bool(self.doc["success"])

    @property
    def series(self) -> dict | None:
        return self.doc.get("series") or None

    @property
    def contact(self) -> list[dict]:
        return self.doc.get("contact") or []

    @property
    def static(self) -> dict | None:
        """The static state in the hole (None in documents from before inclined holes)."""
        return self.doc.get("static")

    @property
    def inclined(self) -> bool:
        """The hole is inclined and the document has its static state."""
        return self.static is not None and float(self.static["inclination_deg"]) > 0

    @property
    def components(self) -> list[Component]:
        return components(self.case)

    @property
    def supports_m(self) -> list[float]:
        """Lateral supports: the bit face and every stabilizer centre, m."""
        return [0.0] + [c.centre_m for c in self.components if c.kind == "stabilizer"]

    @property
    def rpm(self) -> float:
        return float(self.case["operation"]["rotary_speed_rpm"])

    @property
    def vard_hz(self) -> float | None:
        """The VARD force frequency (Hz), None without a VARD tool that pushes."""
        for comp in self.case["string"]:
            if comp["kind"] == "vard_tool" and comp.get("force_amplitude_n", 0) > 0:
                return float(comp["frequency_hz"])
        return None

    @property
    def axial_hz(self) -> list[float]:
        return list(self.doc["natural_frequencies_hz"]["axial"])

    @property
    def lateral_hz(self) -> list[float]:
        """One lateral frequency per mode (`lateral_per_mode`; a document from before it
        lists each once per plane about the hole's axis)."""
        freqs = self.doc["natural_frequencies_hz"]
        return list(freqs.get("lateral_per_mode") or freqs["lateral"][0::2])

    @property
    def margins(self) -> list[dict]:
        return list(self.doc["resonance"].get("margins") or [])

    @property
    def required_margin(self) -> float:
        return float(self.doc["resonance"].get("required_margin", 0.0))

    def natural_hz(self, family: str, number: int) -> float | None:
        """f_n (Hz) of mode `number` (from 1) of 'axial' or 'lateral': as this run's margins
        state it (in an inclined hole the lateral planes differ), else from its list."""
        for m in self.margins:
            if m["mode"] == f"{family} {number}":
                return float(m["natural_frequency_hz"])
        freqs = self.axial_hz if family == "axial" else self.lateral_hz
        return freqs[number - 1] if 0 < number <= len(freqs) else None

    def checked_modes(self, more: list[dict] | None = None) -> dict[str, list[tuple[int, float]]]:
        """The modes the resonance check held clear, per family: [(number, f_n in Hz)].

        The modes named by this run's margins and by `more` (e.g. an optimize request's),
        or without any margin the case's count of modes; f_n of this run (`natural_hz`).
        """
        numbers: dict[str, set[int]] = {"axial": set(), "lateral": set()}
        for m in self.margins + list(more or []):
            family, _, number = str(m["mode"]).partition(" ")
            if family in numbers and number.isdigit():
                numbers[family].add(int(number))
        if not any(numbers.values()):
            count = int(self.case.get("resonance", {}).get("modes", 4))
            numbers = {k: set(range(1, count + 1)) for k in numbers}
        out: dict[str, list[tuple[int, float]]] = {}
        for family, chosen in numbers.items():
            found = [(n, self.natural_hz(family, n)) for n in sorted(chosen)]
            out[family] = [(n, f) for n, f in found if f is not None]
        return out

    def harmonics(self) -> list[int]:
        """Rotary harmonic orders k of the case's resonance settings and of its margins."""
        orders = set(self.case.get("resonance", {}).get("rotary_harmonics") or [])
        return sorted(orders | rotary_orders(self.margins))


@dataclass(frozen=True)
class Source:
    """What a report is made of: the runs (one, or baseline and optimized) and the optimization."""

    kind: str  # "simulation" or "optimization"
    runs: tuple[Run, ...]  # simulation: (run,); optimization: (baseline, optimized?)
    optimization: dict | None
    optimized_case: dict | None  # the optimized case document (even if not simulated)

    @property
    def name(self) -> str:
        return str(self.runs[0].doc["case"])

    @property
    def baseline(self) -> Run:
        return self.runs[0]

    @property
    def optimized(self) -> Run | None:
        return self.runs[1] if len(self.runs) > 1 else None

    @property
    def latest(self) -> Run:
        """The design the report recommends: the optimized one when there is one."""
        return self.runs[-1]

    @property
    def inclined(self) -> bool:
        return any(r.inclined for r in self.runs)


def field_path(where: str, path: str) -> str:
    return f"{where}.{path}" if where else path


def need(doc, path: str, kind, where: str = ""):
    """The value at dotted `path` of `doc`, checked to be of `kind` (ReportError if not)."""
    value = doc
    for part in path.split("."):
        if not isinstance(value, dict) or part not in value:
            raise ReportError(f"{field_path(where, path)}: missing")
        value = value[part]
    if not isinstance(value, kind) or (isinstance(value, bool) and kind is Real):
        name = {Real: "a number", list: "a list", dict: "an object", str: "text"}[kind]
        raise ReportError(f"{field_path(where, path)}: must be {name}")
    return value


def check_case(case: dict, where: str) -> None:
    need(case, "wellbore.hole_diameter_m", Real, where)
    need(case, "operation.rotary_speed_rpm", Real, where)
    need(case, "operation.weight_on_bit_n", Real, where)
    string = need(case, "string", list, where)
    if not string:
        raise ReportError(f"{field_path(where, 'string')}: empty")
    for i, comp in enumerate(string):
        at = field_path(where, f"string[{i}]")
        if not isinstance(comp, dict):
            raise ReportError(f"{at}: must be an object")
        need(comp, "kind", str, at)
        for key in ("length_m", "outer_diameter_m", "inner_diameter_m"):
            need(comp, key, Real, at)


def _check_simulation(doc: dict, where: str = "") -> None:
    for key in SIMULATION_KEYS:
        if key not in doc:
            raise ReportError(f"{field_path(where, key)}: missing")
    check_case(need(doc, "input", dict, where), field_path(where, "input"))
    need(doc, "natural_frequencies_hz.axial", list, where)
    need(doc, "natural_frequencies_hz.lateral", list, where)
    need(doc, "resonance.margins", list, where)
    if doc.get("mode_shapes") is not None:
        for key in ("lateral_heights_m", "lateral", "axial_heights_m", "axial"):
            need(doc, f"mode_shapes.{key}", list, where)
    if doc.get("series") is not None:
        for key in ("time_s", "bit_force_n", "spans", "spectrum_frequency_hz"):
            need(doc, f"series.{key}", list, where)
    if doc.get("static") is not None:  # optional: older documents have no static state
        for key in STATIC_NUMBERS:
            need(doc, f"static.{key}", Real, where)
        for key in ("supports", "spans"):
            need(doc, f"static.{key}", list, where)
        for key in ("shape_heights_m", "shape_high_side_m"):
            if key in doc["static"]:
                need(doc, f"static.{key}", list, where)
    if not isinstance(doc.get("contact") or [], list):
        raise ReportError(f"{field_path(where, 'contact')}: must be a list")


def read_result(doc) -> Source:
    """The checked view of a result document; ReportError for anything else."""
    if not isinstance(doc, dict):
        raise ReportError(f"a result document is a JSON object, not {type(doc).__name__}")
    if all(k in doc for k in OPTIMIZATION_KEYS):
        baseline = need(doc, "baseline", dict)
        _check_simulation(baseline, "baseline")
        runs = [Run("baseline", baseline)]
        if doc["optimized"] is not None:
            _check_simulation(need(doc, "optimized", dict), "optimized")
            runs.append(Run("optimized", doc["optimized"]))
        case = doc.get("case") if isinstance(doc.get("case"), dict) else None
        if case is not None:
            check_case(case, "case")
        elif len(runs) > 1:
            case = runs[1].case
        return Source("optimization", tuple(runs), doc, case)
    if "natural_frequencies_hz" in doc and "input" not in doc and "series" not in doc:
        raise ReportError(
            "this is a modes result (bha modes): a report needs a simulation or an "
            "optimization result (bha simulate / bha optimize)"
        )
    if all(k in doc for k in SIMULATION_KEYS):
        _check_simulation(doc)
        return Source("simulation", (Run("simulation", doc),), None, None)
    raise ReportError(
        "not a simulation, optimization or sweep result document: expected the keys of "
        f"bha simulate ({', '.join(SIMULATION_KEYS)}), of bha optimize "
        f'({", ".join(OPTIMIZATION_KEYS)}) or "kind": "sweep" (bha sweep)'
    )

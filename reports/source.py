"""What a report is made of: the typed result (documents/results/) and the views the report draws.

A simulation result (`bha simulate`) or an optimization result (`bha optimize`) becomes a
`Source` of runs; a sweep result is viewed by reports/sweep/source.py. The documents are
validated once, by documents.results.documents.read_result; the report reads the validated
document's JSON form (`doc`) and its typed margins.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from documents.heights import boundaries
from documents.results.optimization import OptimizationResult
from documents.results.simulation import ResonanceMargin, SimulationResult
from reports.units import label

HOLD_N = 500.0  # a bit side force smaller than this (N) holds the angle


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


def rotary_orders(margins: list[ResonanceMargin]) -> set[int]:
    """The rotary harmonic orders k of margins."""
    return {m.excitation.harmonic for m in margins if m.excitation.kind == "rotary"}


def design_values(design: dict) -> dict[str, tuple[str, float, str]]:
    """A design document flattened: key -> (variable in words, SI value, field of its unit)."""
    out: dict[str, tuple[str, float, str]] = {}
    for key, value in design.items():
        if value is None or value == []:
            continue  # a variable the request did not have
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
    string = case["string"]
    bounds = boundaries(np.array([float(comp["length_m"]) for comp in string]))
    return [
        Component(i, comp["kind"], float(bounds[i]), float(bounds[i + 1]), comp)
        for i, comp in enumerate(string)
    ]


@dataclass(frozen=True)
class Run:
    """One simulation result (a whole `bha simulate` document) and what is derived from it."""

    label: str  # "simulation", "baseline" or "optimized"
    result: SimulationResult | None  # None: a case drawn unsimulated (a sweep's base case)
    doc: dict  # its JSON form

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
        """One lateral frequency per mode (the modes the margins number)."""
        return list(self.doc["natural_frequencies_hz"]["lateral_per_mode"])

    def family_hz(self, family: str) -> list[float]:
        """The natural frequencies of 'axial' or 'lateral' (one per mode), Hz."""
        return self.axial_hz if family == "axial" else self.lateral_hz

    @property
    def margins(self) -> list[ResonanceMargin]:
        return list(self.result.resonance.margins)

    @property
    def required_margin(self) -> float:
        return self.result.resonance.required_margin

    def natural_hz(self, family: str, number: int) -> float | None:
        """f_n (Hz) of mode `number` (from 1) of 'axial' or 'lateral': as this run's margins
        state it (in an inclined hole the lateral planes differ), else from its list."""
        for m in self.margins:
            if (m.family, m.mode) == (family, number):
                return m.natural_frequency_hz
        freqs = self.family_hz(family)
        return freqs[number - 1] if 0 < number <= len(freqs) else None

    def checked_modes(
        self, more: list[ResonanceMargin] | None = None
    ) -> dict[str, list[tuple[int, float]]]:
        """The modes the resonance check held clear, per family: [(number, f_n in Hz)].

        The modes named by this run's margins and by `more` (e.g. an optimize request's),
        or without any margin the case's count of modes; f_n of this run (`natural_hz`).
        """
        numbers: dict[str, set[int]] = {"axial": set(), "lateral": set()}
        for m in self.margins + list(more or []):
            numbers[m.family].add(m.mode)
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
    optimization: dict | None  # the optimization result's JSON form
    optimized_case: dict | None  # the optimized case document (even if not simulated)
    request_margins: tuple[ResonanceMargin, ...] = ()  # the optimization's, at its design
    units: str = "si"  # the tables' units: "si", or "field" (field unit first, SI after)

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


def _run(label: str, result: SimulationResult) -> Run:
    return Run(label, result, result.to_dict())


def source_of(result: SimulationResult | OptimizationResult, units: str = "si") -> Source:
    """The runs of a simulation or optimization result, its tables in `units`; ReportError
    when there are none."""
    if isinstance(result, SimulationResult):
        return Source("simulation", (_run("simulation", result),), None, None, (), units)
    if result.baseline is None:
        raise ReportError(
            "optimization result: baseline: the request's case could not be simulated "
            f"({result.message}); there is nothing to report"
        )
    runs = [_run("baseline", result.baseline)]
    if result.optimized is not None:
        runs.append(_run("optimized", result.optimized))
    doc = result.to_dict()
    return Source("optimization", tuple(runs), doc, doc["case"], tuple(result.margins), units)

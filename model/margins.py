"""The resonance margins of MODEL.md: which natural frequency is held away from which
excitation, and by how much. One list of pairs serves the model's results (numbers), the
optimizer's constraints (CasADi expressions) and, through the results, the reports.

Each of the first `modes` axial natural frequencies is held away from the VARD frequency
and from every rotary harmonic k rpm / 60; each of the first `modes` lateral ones from
every rotary harmonic, and twice it from the VARD frequency (the principal parametric
resonance, through which the axial VARD force drives lateral motion). The margin is
|factor f_n - f_e| / (factor f_n), a ratio.
"""

from __future__ import annotations

from dataclasses import dataclass

from documents.results.simulation import Excitation, ResonanceMargin


@dataclass(frozen=True)
class MarginPair:
    """A natural frequency (family, 1-based mode) and the excitation it is held from."""

    family: str  # "axial" or "lateral"
    mode: int  # 1-based, within the family
    excitation: str  # "rotary", "vard" or "vard_parametric" (f_V against 2 f_n)
    harmonic: int | None = None  # k of a rotary excitation

    @property
    def factor(self) -> float:
        """2 for the parametric margin (f_V against twice a lateral f_n), else 1."""
        return 2.0 if self.excitation == "vard_parametric" else 1.0

    def excitation_hz(self, rpm, vard_hz):
        """The excitation's frequency, Hz (numbers, or CasADi expressions)."""
        return self.harmonic * rpm / 60 if self.excitation == "rotary" else vard_hz

    def gap(self, natural_hz, rpm, vard_hz):
        """(factor f_n - f_e) / (factor f_n): signed, positive with f_n above (a ratio)."""
        held = self.factor * natural_hz
        return (held - self.excitation_hz(rpm, vard_hz)) / held

    def document(
        self, natural_hz: float, excitation_hz: float, margin: float, required: float, met: bool
    ) -> ResonanceMargin:
        """This pair's margin as the results state it."""
        return ResonanceMargin(
            family=self.family,
            mode=self.mode,
            natural_frequency_hz=float(natural_hz),
            excitation=Excitation(kind=self.excitation, harmonic=self.harmonic),
            excitation_frequency_hz=float(excitation_hz),
            margin=float(margin),
            required=float(required),
            satisfied=bool(met),
        )


def margin_pairs(axial: int, lateral: int, harmonics, vard: bool) -> list[MarginPair]:
    """Every pair checked for `axial` and `lateral` modes, the rotary `harmonics` and a
    VARD tool that excites (`vard`), axial modes first, in mode order."""
    rotary = [("rotary", k) for k in harmonics]
    axial_exc = ([("vard", None)] if vard else []) + rotary
    pairs = [MarginPair("axial", i + 1, kind, k) for i in range(axial) for kind, k in axial_exc]
    for j in range(lateral):
        pairs += [MarginPair("lateral", j + 1, kind, k) for kind, k in rotary]
        if vard:
            pairs.append(MarginPair("lateral", j + 1, "vard_parametric"))
    return pairs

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


@dataclass(frozen=True)
class MarginPair:
    """A natural frequency (family, 1-based mode) and the excitation it is held from."""

    family: str  # "axial" or "lateral"
    mode: int  # 1-based, within the family
    excitation: str  # "vard" or "rotary"
    harmonic: int | None  # k of a rotary excitation
    factor: float  # 2 for the parametric margin (f_V against twice a lateral f_n), else 1

    @property
    def mode_label(self) -> str:
        return f"{self.family} {self.mode}"

    @property
    def excitation_label(self) -> str:
        if self.excitation == "rotary":
            return f"rotary x{self.harmonic}"
        return "vard vs 2 x lateral" if self.factor == 2 else "vard"

    def excitation_hz(self, rpm, vard_hz):
        """The excitation's frequency, Hz (numbers, or CasADi expressions)."""
        return self.harmonic * rpm / 60 if self.excitation == "rotary" else vard_hz

    def gap(self, natural_hz, rpm, vard_hz):
        """(factor f_n - f_e) / (factor f_n): signed, positive with f_n above (a ratio)."""
        held = self.factor * natural_hz
        return (held - self.excitation_hz(rpm, vard_hz)) / held


def margin_pairs(axial: int, lateral: int, harmonics, vard: bool) -> list[MarginPair]:
    """Every pair checked for `axial` and `lateral` modes, the rotary `harmonics` and a
    VARD tool that excites (`vard`), axial modes first, in mode order."""
    rotary = [("rotary", k) for k in harmonics]
    axial_exc = ([("vard", None)] if vard else []) + rotary
    pairs = [
        MarginPair("axial", i + 1, kind, k, 1.0) for i in range(axial) for kind, k in axial_exc
    ]
    for j in range(lateral):
        pairs += [MarginPair("lateral", j + 1, kind, k, 1.0) for kind, k in rotary]
        if vard:
            pairs.append(MarginPair("lateral", j + 1, "vard", None, 2.0))
    return pairs

"""Convergence with mode count: errors against the independent FE model, contact figures.

Run: .venv/bin/python -m bench.convergence [CASE]  (markdown table on stdout)
Frequencies: first four lateral (vs beam FE, 0.1 m) and first six axial (vs bar FE, 2 m);
bit force: steady VARD-harmonic amplitude of the transient vs the bar FE frequency response.
"""

from __future__ import annotations

import json
import sys

import numpy as np

import reference as fe
from model.analysis import run_simulation
from model.examples import CASES_DIR, REFERENCE_CASE, example_case, with_simulation

COUNTS = [(4, 4), (6, 6), (8, 8), (8, 12), (8, 16), (12, 16), (8, 24)]


def main() -> None:
    name = sys.argv[1] if len(sys.argv) > 1 else REFERENCE_CASE
    doc = json.loads((CASES_DIR / f"{name}.json").read_text())
    lat_fe = fe.lateral_frequencies(doc, mesh_m=0.1, torque=True, count=8)[0::2]
    ax_fe = fe.axial_frequencies(doc, mesh_m=2.0, count=6)
    bit_fe = fe.bit_force_amplitude(doc, mesh_m=2.0)
    print(
        f"case {name}: FE lateral {np.round(lat_fe, 4)}, axial {np.round(ax_fe, 4)}, "
        f"bit force {bit_fe:.0f} N"
    )
    print(
        "| axial + lateral modes | lateral err % (max of 4) | axial err % (max of 6) | "
        "bit force err % | severity N | span contact fraction | peak N | integrate s | steps |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for na, nl in COUNTS:
        r, _ = run_simulation(with_simulation(example_case(name), axial_modes=na, lateral_modes=nl))
        f = r.natural_frequencies_hz
        lat = np.array(f.lateral[0:8:2])
        lat_err = 100 * np.max(np.abs(lat[: len(lat_fe)] / lat_fe[: len(lat)] - 1))
        ax = np.array(f.axial[: min(6, na)])
        ax_err = 100 * np.max(np.abs(ax / ax_fe[: len(ax)] - 1))
        ax_note = "" if na >= 6 else f" (only {na})"
        bit_err = 100 * (r.bit_force.dynamic_amplitude_n / bit_fe - 1)
        worst = max(r.contact, key=lambda c: c.mean_force_n)
        print(
            f"| {na} + {nl} | {lat_err:.4f} | {ax_err:.4f}{ax_note} | {bit_err:+.2f} | "
            f"{r.contact_severity_n:.0f} | {worst.contact_time_fraction:.3f} (span {worst.span}) | "
            f"{worst.peak_force_n:.0f} | {r.stats['integrate_s']:.2f} | {r.stats['steps']} |",
            flush=True,
        )


if __name__ == "__main__":
    main()

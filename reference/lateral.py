"""Lateral natural frequencies, mode shapes and buckling weight of the pinned BHA beam.

About the straight, unloaded state (no wall contact); ``reference.static`` has the
frequencies about the static state of an inclined hole.
"""

from __future__ import annotations

import numpy as np

from reference.beam import beam_system, lateral_matrices
from reference.eigen import lowest_eigs, to_hz


def lateral_frequencies(
    case: dict, mesh_m: float = 0.1, torque: bool = False, count: int = 4
) -> np.ndarray:
    """Lowest ``count`` lateral natural frequencies (Hz, ascending) of the pinned BHA.

    torque=False: one plane (K = K_E + K_G(N0)). torque=True: the two planes coupled by the
    driving torque energy 1/2 int T_b (v_s w_ss - w_s v_ss) ds, both planes' frequencies.
    """
    k, m = lateral_matrices(case, mesh_m, torque)
    lam, _ = lowest_eigs(k, m, count)
    return to_hz(lam)


def lateral_mode_shapes(
    case: dict, mesh_m: float = 0.1, count: int = 4
) -> tuple[np.ndarray, np.ndarray]:
    """Nodes (m) and one-plane mode shapes v (count, n_nodes), max |v| scaled to 1."""
    sysm = beam_system(case, mesh_m)
    k, m = lateral_matrices(case, mesh_m, torque=False, sysm=sysm)
    _, vec = lowest_eigs(k, m, count)
    full = np.zeros((2 * len(sysm["nodes"]), count))
    full[sysm["free"]] = vec
    shapes = full[0::2].T
    return sysm["nodes"], shapes / np.abs(shapes).max(axis=1, keepdims=True)


def critical_weight_on_bit(case: dict, mesh_m: float = 0.1) -> float:
    """Weight on bit (N) at which the lowest lateral eigenvalue (torque off) reaches zero.

    Solves (K_E + K_G(weight part)) x = WOB K_G1 x for its lowest WOB.
    """
    sysm = beam_system(case, mesh_m)
    f = sysm["free"]
    a = (sysm["KE"] + sysm["KGW"])[f][:, f]
    lam, _ = lowest_eigs(a, sysm["KG1"][f][:, f], 1)
    return float(lam[0])

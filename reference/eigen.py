"""Generalized symmetric eigenproblems K x = omega^2 M x and their frequencies in Hz."""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla


def lowest_eigs(k: sp.spmatrix, m: sp.spmatrix, count: int) -> tuple[np.ndarray, np.ndarray]:
    """The ``count`` eigenpairs of K x = lambda M x nearest 0 (the lowest unless buckled).

    Dense for small systems, otherwise sparse shift-invert about 0 from a fixed start
    vector (ARPACK's default is random: the figures would move at 1e-12 between runs);
    ascending.
    """
    if k.shape[0] <= max(200, 2 * count + 2):
        lam, vec = sla.eigh(k.toarray(), m.toarray())
        return lam[:count], vec[:, :count]
    start = np.ones(k.shape[0])
    lam, vec = spla.eigsh(k.tocsc(), k=count, M=m.tocsc(), sigma=0.0, which="LM", v0=start)
    order = np.argsort(lam)
    return lam[order], vec[:, order]


def to_hz(lam: np.ndarray) -> np.ndarray:
    """Frequencies (Hz) from eigenvalues omega^2 (rad^2/s^2); a negative one (buckled) gives -f."""
    return np.sign(lam) * np.sqrt(np.abs(lam)) / (2 * np.pi)

"""Linear checks of a transient model: frequencies, modal damping and the steady response.

Without wall contact: the one-plane natural frequencies (Hz), the mud-only modal damping
ratios zeta = phi^T C phi / (2 omega phi^T M phi), and the steady response radius (m) per
span to the eccentric rotating load at the rotary speed, about the static state.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse.linalg as spla

from reference.eigen import lowest_eigs, to_hz


def linear_checks(model: dict) -> dict:
    """Frequencies, modal damping ratios and the steady linear response at the rotary speed."""
    nf, om = model["nf"], model["omega"]
    k1, m1, c1 = (model[key][:nf][:, :nf] for key in ("K", "M", "C"))
    lam, vec = lowest_eigs(k1.tocsc(), m1.tocsc(), 4)
    w_n = np.sqrt(np.abs(lam))
    zeta = np.array(
        [(p @ (c1 @ p)) / (2 * w * (p @ (m1 @ p))) for p, w in zip(vec.T, w_n, strict=True)]
    )
    dyn = (model["K"] - om**2 * model["M"] + 1j * om * model["C"]).tocsc()
    force = np.concatenate([model["f1"], -1j * model["f1"]]).astype(complex)
    u = spla.spsolve(dyn, force)
    nrows, nspan = model["node_rows"], model["node_span"]
    uv, uw = nrows @ u[:nf], nrows @ u[nf:]
    phase = np.exp(1j * np.linspace(0, 2 * np.pi, 73))
    r = np.hypot((uv[:, None] * phase).real, (uw[:, None] * phase).real).max(axis=1)
    n_span = len(model["pins"]) - 1
    amp = np.zeros(n_span)
    np.maximum.at(amp, nspan, r)
    return {
        "lateral_hz": to_hz(lam),
        "zeta": zeta,
        "rotary_hz": om / (2 * np.pi),
        "frf_amp_m": amp,
    }

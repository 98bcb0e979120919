"""The Newmark step's contact, condensed exactly onto the stations that touch the wall.

The step equation A x + U f(U^T x) = rhs (A the constant Newmark matrix, U the stations'
shape columns in both planes, f the Hertz force in N) is solved as: the linear predictor
x_lin = A^-1 rhs; with Z = A^-1 U (cached per station, computed once) and G = U^T Z (m/N),
the station displacements y (m) solve y + G f(y) = U^T x_lin by Newton iterations with a
backtracking line search; then x = x_lin - Z f(y). The active set grows until no other
station penetrates.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from reference.contact import dense_tangent, hertz_force


def solve_stations(
    g: np.ndarray,
    y_lin: np.ndarray,
    clear: np.ndarray,
    kh: np.ndarray,
    tol: float = 1e-11,
    maxit: int = 60,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, int, bool]:
    """Solve y + G f(y) = y_lin (Newton, backtracking); y, f, |F|, iterations, converged.

    ``tol`` (m): the largest Newton step accepted as converged.
    """
    y = y_lin.copy()
    eye = np.eye(len(y))
    converged, it = False, 0
    while not converged and it < maxit:
        it += 1
        f, tangent, _ = hertz_force(y, clear, kh)
        res = y + g @ f - y_lin
        step = -np.linalg.solve(eye + g @ dense_tangent(tangent), res)
        r0, lam = np.linalg.norm(res), 1.0
        while lam > 1e-4:
            yt = y + lam * step
            ft, _, _ = hertz_force(yt, clear, kh, jac=False)
            if np.linalg.norm(yt + g @ ft - y_lin) <= (1 - 1e-4 * lam) * r0 or r0 == 0:
                break
            lam *= 0.5
        y = y + lam * step
        converged = bool(np.max(np.abs(lam * step)) < tol)
    f, _, mag = hertz_force(y, clear, kh, jac=False)
    return y, f, mag, it, converged


class CondensedContact:
    """Contact of one Newmark step on the factorized A (``lu``), stations ``b`` (shape rows).

    Keeps the columns Z = A^-1 U of every station met so far, and the Newton work done
    (``newton_iterations``, ``newton_failures``).
    """

    def __init__(
        self, lu: spla.SuperLU, b: sp.csr_matrix, clear: np.ndarray, kh: np.ndarray, nf: int
    ):
        self.lu, self.b, self.clear, self.kh, self.nf = lu, b, clear, kh, nf
        n_st = len(clear)
        self.zv = np.zeros((2 * nf, n_st))  # A^-1 U columns per station, v and w directions
        self.zw = np.zeros((2 * nf, n_st))
        self.have = np.zeros(n_st, dtype=bool)
        self.newton_iterations, self.newton_failures = 0, 0

    def y(self, x: np.ndarray) -> np.ndarray:
        """Station displacements [y_v, y_w] (m) of the DOFs x."""
        return np.concatenate([self.b @ x[: self.nf], self.b @ x[self.nf :]])

    def penetrating(self, x: np.ndarray) -> np.ndarray:
        """Indices of the stations beyond their clearance at x."""
        y, n_st = self.y(x), len(self.clear)
        return np.flatnonzero(np.hypot(y[:n_st], y[n_st:]) > self.clear)

    def _columns(self, need: np.ndarray) -> None:
        """Z = A^-1 U for the stations ``need`` (both directions), computed once each."""
        nf = self.nf
        rhs_u = np.zeros((2 * nf, 2 * need.size))
        bt = self.b[need].T.toarray()
        rhs_u[:nf, : need.size] = bt
        rhs_u[nf:, need.size :] = bt
        z = self.lu.solve(rhs_u)
        self.zv[:, need], self.zw[:, need] = z[:, : need.size], z[:, need.size :]
        self.have[need] = True

    def solve(
        self, x_lin: np.ndarray, prev: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
        """x (m) of the step from the predictor x_lin, starting from the active set ``prev``.

        Returns x, the active stations and their |F| (N; None when none is active).
        """
        nf, x_new, mag = self.nf, x_lin, None
        active = np.union1d(prev, self.penetrating(x_lin))
        while active.size:
            need = active[~self.have[active]]
            if need.size:
                self._columns(need)
            zs = np.hstack([self.zv[:, active], self.zw[:, active]])
            bs = self.b[active]
            g = np.vstack([bs @ zs[:nf], bs @ zs[nf:]])
            g = 0.5 * (g + g.T)
            y_lin = np.concatenate([bs @ x_lin[:nf], bs @ x_lin[nf:]])
            _, f, mag, its, ok = solve_stations(g, y_lin, self.clear[active], self.kh[active])
            self.newton_iterations += its
            self.newton_failures += not ok
            x_new = x_lin - zs @ f
            extra = np.setdiff1d(self.penetrating(x_new), active)
            if extra.size == 0:
                break
            active = np.union1d(active, extra)
        return x_new, active, mag

"""Assumed modes: multi-span lateral eigenfunctions, axial eigenfunctions + correction modes.

The Ritz spaces (model.lateral, model.axial) are symbolic in the parameters. Their lowest
eigenpairs are the root of `(K - lambda M) phi = 0, phi^T M phi = 1`, reached inside
CasADi by one Newton step from a numeric eigensolution, so the modes, and everything
reduced with them, have exact derivatives with respect to every parameter (implicit
function theorem), stabilizer positions included. The axial basis adds static correction
("force") modes: the VARD force's, so a high forcing frequency needs no high modes
(Yigit & Christoforou), and each span's shortening under its lateral deflection. In an
inclined hole the lateral basis adds the sag under gravity and, for each span that may
rest on the wall, the responses to loads over its contact window (`window_loads`).
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np
import scipy.linalg
import scipy.sparse
import scipy.sparse.linalg

from model import axial, lateral
from model.layout import Layout, axial_dof_at, quadrature_points
from model.parameters import symbols


@dataclass(frozen=True)
class Resolution:
    """Mode counts and the Ritz resolution under them."""

    axial_modes: int
    lateral_modes: int
    bubbles: int = 8  # clamped bubble functions per span (lateral Ritz space)
    gauss_order: int = 12  # Gauss points per segment for the Ritz matrices (bubbles + 4: exact)
    nonlinear_order: int = 6  # Gauss points per segment for the axial-lateral coupling terms
    gravity_mode: bool = False  # a lateral correction mode for the gravity of an inclined hole


def refined_eigenpairs(k, m, guess, count: int):
    """Eigenpairs of (k, m) by one Newton step from a converged numeric guess (MX).

    Unknowns per mode: phi and lambda with (k - lambda m) phi = 0, phi^T m phi = 1. From a
    guess that solves these to round-off, one step changes nothing numerically, and its
    derivative with respect to k and m is the implicit-function derivative of the exact
    eigenpair (the step's own derivative terms are multiplied by the zero residual).
    """
    n = k.shape[0]
    phis, lams = [], []
    for i in range(count):
        phi, lam = guess[i * n : (i + 1) * n], guess[count * n + i]
        mphi = ca.mtimes(m, phi)
        residual = ca.vertcat(ca.mtimes(k, phi) - lam * mphi, (ca.dot(phi, mphi) - 1) / 2)
        jac = ca.blockcat([[k - lam * m, -mphi], [mphi.T, ca.MX(1, 1)]])
        step = ca.solve(jac, residual, "qr")  # sparse QR: J is indefinite, zero diagonal
        phis.append(phi - step[:n])
        lams.append(lam - step[n])
    return ca.horzcat(*phis), ca.vertcat(*lams)


def numeric_eigen(k, m, count: int) -> tuple[np.ndarray, np.ndarray]:
    """Lowest eigenpairs, mass-normalised, each with its largest entry positive.

    Dense arrays, or sparse ones (the axial bar of the whole string: shift-invert Lanczos
    about zero, k being positive definite, instead of a dense solve of hundreds of dofs).
    """
    if scipy.sparse.issparse(k):
        start = np.ones(k.shape[0])  # ARPACK's default start is random: results would vary
        lam, phi = scipy.sparse.linalg.eigsh(k, count, m, sigma=0.0, which="LM", v0=start)
        order = np.argsort(lam)
        lam, phi = lam[order], phi[:, order]
        phi /= np.sqrt(np.einsum("ij,ij->j", phi, m @ phi))
    else:
        lam, phi = scipy.linalg.eigh(k, m, subset_by_index=[0, count - 1])
    for i in range(count):
        j = np.argmax(np.abs(phi[:, i]))
        phi[:, i] *= np.sign(phi[j, i])
    return lam, phi


def guess_vector(lam: np.ndarray, phi: np.ndarray) -> np.ndarray:
    return np.concatenate([phi.T.ravel(), lam])


def correction_modes(k, m, modes, loads):
    """Modes plus the static responses to `loads`, M-orthonormalised (MX).

    Static ("force") correction modes carry the quasi-static part of a response that the
    retained eigenmodes cannot: the VARD force at its tool, and each span's axial
    shortening under its lateral deflection (a pair of opposite forces at its supports).
    Each is `k^-1 (f - m Phi Phi^T f)`, M-orthogonal to the eigenmodes Phi by construction
    (Phi^T m k^-1 = Lambda^-1 Phi^T), which avoids subtracting nearly equal displacements;
    then orthogonalised against the correction modes before it.
    """
    basis = modes
    for f in loads:
        psi = ca.solve(k, f - ca.mtimes(m, ca.mtimes(modes, ca.mtimes(modes.T, f))), "csparse")
        extra = basis[:, modes.shape[1] :]
        psi = psi - ca.mtimes(extra, ca.mtimes(extra.T, ca.mtimes(m, psi)))
        basis = ca.horzcat(basis, psi / ca.sqrt(ca.dot(psi, ca.mtimes(m, psi))))
    return basis


def lateral_projection(r: dict, phi, kl) -> dict:
    """The lateral part of the reduced model: the Ritz matrices `r` (`Reducer.ritz`'s outputs)
    projected on the lateral basis phi (Ritz x modes), kl the Ritz stiffness (bending +
    geometric)."""
    torque = r["lateral_torque"]
    mass_l = ca.mtimes([phi.T, r["lateral_mass"], phi])
    return {
        "lateral_mass": mass_l,
        "lateral_mass_inverse": ca.inv(mass_l),
        "lateral_stiffness": ca.mtimes([phi.T, kl, phi]),
        "lateral_damping": ca.mtimes([phi.T, r["lateral_damping"], phi]),
        "lateral_torque": ca.mtimes([phi.T, torque - torque.T, phi]),
        "lateral_eccentric_load": ca.mtimes(phi.T, r["lateral_eccentric_load"]),
        "lateral_seed": ca.solve(mass_l, ca.mtimes(phi.T, r["lateral_initial_shape"])),
        "lateral_slopes": ca.mtimes(phi.T, r["lateral_slopes"]),
        "lateral_station_shapes": ca.mtimes(phi.T, r["lateral_station_shapes"]),
        "lateral_gravity_load": ca.mtimes(phi.T, r["lateral_gravity_load"]),
        **{
            k: ca.mtimes(phi.T, r[f"lateral_{k}"])
            for k in (
                "support_stiffness",
                "support_slope_below",
                "support_slope_above",
                "support_torque",
            )
        },
        "support_gravity": r["lateral_support_gravity"],
        "support_station_shapes": r["support_station_shapes"],
        "slope_weights": r["slope_weights"],
        "span_compliance": r["span_compliance"],
        "lateral_basis": phi,
        "support_heights_m": r["support_heights_m"],
    }


@dataclass(frozen=True)
class Reducer:
    """Built functions turning parameters into the reduced (modal) model."""

    layout: Layout
    resolution: Resolution
    ritz: ca.Function  # p -> Ritz matrices (numeric use: eigen guesses)
    reduce: ca.Function  # (p, lateral_guess, axial_guess) -> reduced model

    def guesses(self, p: np.ndarray) -> dict[str, np.ndarray]:
        """Numeric eigensolutions of both Ritz spaces at p (the rootfinders' start)."""
        r = self.ritz(p=p)
        kl = (r["lateral_bending"] + r["lateral_geometric"]).full()
        lam_l, phi_l = numeric_eigen(kl, r["lateral_mass"].full(), self.resolution.lateral_modes)
        ka, ma = _sparse(r["axial_stiffness"]), _sparse(r["axial_mass"])
        lam_a, phi_a = numeric_eigen(ka, ma, self.resolution.axial_modes)
        return {
            "lateral_guess": guess_vector(lam_l, phi_l),
            "axial_guess": guess_vector(lam_a, phi_a),
        }

    def __call__(self, p: np.ndarray, guesses: dict | None = None) -> dict[str, np.ndarray]:
        """Reduced model at p, as numpy arrays (`guesses`: `guesses(p)` when known)."""
        out = self.reduce(p=p, **(self.guesses(p) if guesses is None else guesses))
        return {k: v.full() for k, v in out.items()}


def _sparse(matrix: ca.DM) -> scipy.sparse.csc_matrix:
    """A CasADi matrix as scipy's (CasADi stores compressed columns too)."""
    sp = matrix.sparsity()
    return scipy.sparse.csc_matrix(
        (np.array(matrix.nonzeros()), sp.row(), sp.colind()), shape=matrix.shape
    )


def _ritz_function(layout: Layout, res: Resolution):
    p_sym = symbols(layout)
    p_vec = ca.vertcat(*p_sym.values())
    lat = lateral.ritz_matrices(layout, p_sym, res.bubbles, res.gauss_order)
    ax = axial.fe_matrices(layout, p_sym)
    lengths = p_sym["lengths_m"]
    geometry = lateral.span_geometry(layout, lengths)
    spans, comps, fracs, wfracs = lateral.point_arrays(
        quadrature_points(layout, res.nonlinear_order)
    )
    xi = lateral.span_xi(geometry, spans, comps, fracs)
    _, d1, _ = lateral.local_shapes(xi, lateral.span_lengths(geometry, spans), res.bubbles)
    at = layout.station_span  # the regular stations at (component, fraction), then windows
    regular = layout.stations
    xi_st = ca.vertcat(
        lateral.span_xi(
            geometry,
            [st.span for st in regular],
            [st.component for st in regular],
            [st.fraction for st in regular],
        ),
        p_sym["window_xi"],
    )
    length_st = lateral.span_lengths(geometry, at)
    shapes, _, _ = lateral.local_shapes(xi_st, length_st, res.bubbles)
    bottom, top = lateral.support_functions(xi_st, length_st)
    outputs = {
        **{f"lateral_{k}": v for k, v in lat.items()},
        **{f"axial_{k}": v for k, v in ax.items()},
        "lateral_slopes": ca.densify(lateral.scatter(layout, spans, res.bubbles, d1).T),
        "lateral_station_shapes": ca.densify(lateral.scatter(layout, at, res.bubbles, shapes).T),
        "support_station_shapes": ca.densify(lateral.support_rows(layout, at, bottom[0], top[0]).T),
        "slope_weights": ca.DM(wfracs) * lateral.gather(lengths, comps),
        "span_compliance": ca.vertcat(
            *axial.span_compliance(layout, lengths, p_sym["shock_sub_stiffness_n_m"])
        ),
        "support_heights_m": ca.vertcat(*geometry[2]),
    }
    return ca.Function("ritz", [p_vec], list(outputs.values()), ["p"], list(outputs))


WINDOW_MODES = 3  # lateral correction modes per span that may rest


def window_loads(layout: Layout) -> list[np.ndarray]:
    """Station weights of the loads of the window correction modes: per window, Legendre
    P_0, P_1, P_2 over its window stations (a force, a couple and their spread over the
    stretch the wall holds; fewer leave the shared case's frequencies at 60 degrees 4.5 %
    off the FE's, a fourth changes them by under 0.5 %)."""
    count, regular = layout.window_stations, len(layout.stations)
    x = 2 * (np.arange(count) + 0.5) / count - 1
    legendre = np.polynomial.legendre.legvander(x, WINDOW_MODES - 1) / count
    loads = []
    for w in range(len(layout.window_spans)):
        for k in range(WINDOW_MODES):
            f = np.zeros(layout.station_count)
            f[regular + w * count : regular + (w + 1) * count] = legendre[:, k]
            loads.append(f)
    return loads


def build_reducer(layout: Layout, res: Resolution) -> Reducer:
    """Build the Ritz and reduction functions of a structure (once per structure)."""
    ritz = _ritz_function(layout, res)
    nl, na = res.lateral_modes, res.axial_modes
    nr_l = ritz.size1_out("lateral_mass")
    p = ca.MX.sym("p", ritz.size1_in(0))
    g_l = ca.MX.sym("lateral_guess", nl * (nr_l + 1))
    g_a = ca.MX.sym("axial_guess", na * (layout.axial_dofs + 1))
    r = ritz(p=p)
    kl = r["lateral_bending"] + r["lateral_geometric"]
    phi_l, _ = refined_eigenpairs(kl, r["lateral_mass"], g_l, nl)
    if res.gravity_mode:  # the static sag under gravity, which the eigenmodes truncate
        phi_l = correction_modes(kl, r["lateral_mass"], phi_l, [r["lateral_weight_load"]])
    if layout.window_spans:  # the static responses to the wall's loads where a span rests
        shapes = r["lateral_station_shapes"]
        loads = [ca.mtimes(shapes, ca.DM(f)) for f in window_loads(layout)]
        phi_l = correction_modes(kl, r["lateral_mass"], phi_l, loads)
    ka, ma, cdamp = r["axial_stiffness"], r["axial_mass"], r["axial_damping"]
    phi_a, _ = refined_eigenpairs(ka, ma, g_a, na)
    ends = [0] + [axial_dof_at(layout, i, 0.5) for i in layout.stabilizers]
    loads = [
        axial.unit_load(layout, ends[j + 1]) - axial.unit_load(layout, ends[j])
        for j in range(layout.span_count)
    ]
    if layout.vard_tool is not None:
        vard = axial.unit_load(layout, axial_dof_at(layout, layout.vard_tool, 0.5))
        loads.insert(0, vard)
    basis_a = correction_modes(ka, ma, phi_a, loads)
    mass_a = ca.mtimes([basis_a.T, ma, basis_a])
    out = {
        "axial_mass": mass_a,
        "axial_mass_inverse": ca.inv(mass_a),
        "axial_stiffness": ca.mtimes([basis_a.T, ka, basis_a]),
        "axial_damping": ca.mtimes([basis_a.T, cdamp, basis_a]),
        "axial_bit": basis_a[0, :].T,
        "axial_vard": ca.mtimes(basis_a.T, vard)
        if layout.vard_tool is not None
        else ca.MX.zeros(basis_a.shape[1]),
        "axial_span_stretch": ca.horzcat(
            *[(basis_a[ends[j + 1], :] - basis_a[ends[j], :]).T for j in range(layout.span_count)]
        ),
        **lateral_projection(r, phi_l, kl),
        "axial_basis": basis_a,
    }
    reduce = ca.Function(
        "reduce",
        [p, g_l, g_a],
        list(out.values()),
        ["p", "lateral_guess", "axial_guess"],
        list(out),
    )
    return Reducer(layout, res, ritz, reduce)

"""Lagrange's equations of the reduced model, from its energies.

Generalized coordinates q = [a; b; c]: axial modal coordinates a (eigenmodes, then the
VARD correction mode), lateral modal coordinates b (plane v) and c (plane w), with
u = U a, v = Y b, w = Y c. From MODEL.md:

  T = 1/2 a_t' Ma a_t + 1/2 b_t' Ml b_t + 1/2 c_t' Ml c_t
  V = 1/2 a' Ka a + 1/2 b' Kl b + 1/2 c' Kl c + 1/2 T_b b' G c
      + sum_spans [stretch_j F_j + F_j^2 / 2] / C_j

The last line is 1/2 int EA eps^2 with eps = u_s + (v_s^2 + w_s^2)/2 less its linear
part, with the axial field inside each span condensed statically: the span's axial force
is uniform, N_j = (stretch_j + F_j) / C_j, where stretch_j = u(top) - u(bottom) from the
axial modes, F_j = int_span (v_s^2 + w_s^2)/2 ds the foreshortening of its deflection and
C_j = int_span ds/EA (+ 1/k_ss) its compliance. Pointwise strain with a few long axial
modes would lock (a deflected span could not shorten, and would stiffen spuriously); the
local axial field it leaves out equilibrates at hundreds of hertz. Each span's
shortening is carried to the rest of the string by its axial correction mode.
  D = 1/2 a_t' Ca a_t + 1/2 b_t' Cl b_t + 1/2 c_t' Cl c_t   (mud and shock-sub dashpot)

and the generalized forces of the VARD force, the rotating mass eccentricity and the
Hertzian wellbore contact at the stations. T is free of q and M constant, so Lagrange's
equations are M q_tt = f with f = -dV/dq - dD/dq_t + Q: written out by hand in
`_acceleration` (one pass of dense products, the cost of every IDAS residual), checked
against CasADi's derivatives of T and V in the tests; IDAS integrates q_tt = M^-1 f (M^-1
from the reduction, part of the data). T and V also give the energy and the linearized
stiffness and mass (natural frequencies).
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from model.contact import hertz_force, radial_displacement
from model.layout import Layout, quadrature_points

# MX, not SX: the residual is a few dense matrix products instead of ~40k scalar nodes,
# about 3x faster per IDAS step interpreted, and C of seconds to compile (model/compiled.py).
SYM = ca.MX


@dataclass(frozen=True)
class Equations:
    """Built functions of one structure; `data_names` order the packed data vector."""

    data_names: tuple[str, ...]
    data_shapes: tuple[tuple[int, int], ...]
    axial_count: int
    lateral_count: int
    station_span: np.ndarray  # span of every contact station
    clearance_m: np.ndarray  # radial clearance of every contact station
    dae: dict  # {"x", "p", "t", "ode"} for casadi.integrator
    energy: ca.Function  # (q, qd, data) -> mechanical energy, J
    linear: ca.Function  # data -> (stiffness, mass) of the linearized model at q = 0

    @property
    def coordinate_count(self) -> int:
        return self.axial_count + 2 * self.lateral_count

    def pack(self, reduced: dict, operation: dict) -> np.ndarray:
        """Packed data vector from reduced-model arrays and operating values."""
        merged = {**reduced, **operation}
        merged.update({k: np.asarray(merged[v]).T for k, v in TRANSPOSED.items()})
        return np.concatenate(
            [np.asarray(merged[k], dtype=float).reshape(-1, order="F") for k in self.data_names]
        )

    def pack_symbolic(self, reduced: dict, operation: dict):
        """The same packing for CasADi expressions (the optimizer's path)."""
        merged = {**reduced, **operation}
        merged.update({k: merged[v].T for k, v in TRANSPOSED.items()})
        return ca.vertcat(*[ca.vec(merged[k]) for k in self.data_names])


# Shape matrices also stored transposed, so that every product in the residual has its
# long dimension in rows (a contiguous, vectorizable loop in the compiled C).
TRANSPOSED = {
    "lateral_slopes_t": "lateral_slopes",
    "lateral_station_shapes_t": "lateral_station_shapes",
}

OPERATION_NAMES = (
    "torque_on_bit_n_m",
    "rotary_speed_rpm",
    "vard_force_amplitude_n",
    "vard_frequency_hz",
    "hertz_stiffness_n_m1_5",
    "formation_axial_stiffness_n_m",
)


def build_equations(
    layout: Layout, reduced_shapes: dict[str, tuple[int, int]], nonlinear_order: int
) -> Equations:
    """Derive the equations of motion for reduced data of the given shapes."""
    names = [
        "axial_mass",
        "axial_mass_inverse",
        "axial_stiffness",
        "axial_damping",
        "axial_bit",
        "axial_vard",
        "axial_span_stretch",
        "lateral_mass",
        "lateral_mass_inverse",
        "lateral_stiffness",
        "lateral_damping",
        "lateral_torque",
        "lateral_eccentric_load",
        "lateral_slopes",
        "lateral_station_shapes",
        "slope_weights",
        "span_compliance",
    ]
    n_st = len(layout.stations)
    shapes = {k: reduced_shapes[k] for k in names}
    shapes.update({k: reduced_shapes[v][::-1] for k, v in TRANSPOSED.items()})
    names += list(TRANSPOSED)
    shapes.update({k: (1, 1) for k in OPERATION_NAMES})
    shapes["hertz_stiffness_n_m1_5"] = (n_st, 1)
    names += list(OPERATION_NAMES)
    d = {k: SYM.sym(k, *shapes[k]) for k in names}
    data = ca.vertcat(*[ca.vec(d[k]) for k in names])

    na, nl = shapes["axial_mass"][0], shapes["lateral_mass"][0]
    points = quadrature_points(layout, nonlinear_order)
    span_sum = np.zeros((layout.span_count, len(points)))  # sums a span's quadrature points
    for g, (span, *_) in enumerate(points):
        span_sum[span, g] = 1.0
    nq = na + 2 * nl
    q, qd = SYM.sym("q", nq), SYM.sym("qd", nq)
    t = SYM.sym("t")
    a, b, c = q[:na], q[na : na + nl], q[na + nl :]
    ad, bd, cd = qd[:na], qd[na : na + nl], qd[na + nl :]

    kinetic = 0.5 * (
        ca.bilin(d["axial_mass"], ad, ad)
        + ca.bilin(d["lateral_mass"], bd, bd)
        + ca.bilin(d["lateral_mass"], cd, cd)
    )
    v_s = ca.mtimes(d["lateral_slopes"].T, b)
    w_s = ca.mtimes(d["lateral_slopes"].T, c)
    foreshortening = ca.mtimes(span_sum, d["slope_weights"] * (v_s**2 + w_s**2) / 2)
    stretch = ca.mtimes(d["axial_span_stretch"].T, a)
    potential = (
        0.5 * ca.bilin(d["axial_stiffness"], a, a)
        + 0.5 * ca.bilin(d["lateral_stiffness"], b, b)
        + 0.5 * ca.bilin(d["lateral_stiffness"], c, c)
        + 0.5 * d["torque_on_bit_n_m"] * ca.bilin(d["lateral_torque"], b, c)
        + ca.sum1((stretch * foreshortening + foreshortening**2 / 2) / d["span_compliance"])
    )
    clearance = np.array([st.clearance_m for st in layout.stations])
    acceleration = _acceleration(d, ca.sparsify(ca.DM(span_sum)), clearance, q, qd, t, na, nl)
    ode = ca.vertcat(qd, acceleration)
    x = ca.vertcat(q, qd)
    dae = {"x": x, "p": data, "t": t, "ode": ode}
    q0 = ca.DM.zeros(q.shape[0])
    stiffness = ca.substitute(ca.hessian(potential, q)[0], q, q0)
    mass = ca.hessian(kinetic, qd)[0]
    return Equations(
        data_names=tuple(names),
        data_shapes=tuple(shapes[k] for k in names),
        axial_count=na,
        lateral_count=nl,
        station_span=np.array([st.span for st in layout.stations]),
        clearance_m=clearance,
        dae=dae,
        energy=ca.Function(
            "energy", [q, qd, data], [kinetic + potential], ["q", "qd", "data"], ["e"]
        ),
        linear=ca.Function("linear", [data], [stiffness, mass], ["data"], ["stiffness", "mass"]),
    )


def _acceleration(d: dict, span_sum: ca.DM, clearance: np.ndarray, q, qd, t, na: int, nl: int):
    """q_tt = M^-1 f: the generalized forces of MODEL.md written out, not differentiated.

    f = -dV/dq - dD/dq_t + Q of the energies above (a test checks them against CasADi's
    derivatives of those energies). The two lateral planes share every matrix, so they
    are carried as one n x 2 block B = [b c]; the shape matrices come in the data also
    transposed, so no matrix is transposed at run time. `span_sum` (spans x points, sparse)
    sums a span's quadrature points; `clearance` is every station's radial clearance, m.
    """
    a, ad = q[:na], qd[:na]
    lat = ca.horzcat(q[na : na + nl], q[na + nl :])  # B = [b c]
    lat_d = ca.horzcat(qd[na : na + nl], qd[na + nl :])
    slopes = ca.mtimes(d["lateral_slopes_t"], lat)  # points x 2: v_s and w_s
    weighted = d["slope_weights"] * ca.sum2(slopes**2) / 2
    foreshortening = ca.mtimes(span_sum, weighted)  # F_j
    stretch = ca.mtimes(d["axial_span_stretch"].T, a)  # s_j
    span_force = (stretch + foreshortening) / d["span_compliance"]  # N_j
    point_force = ca.mtimes(span_sum.T, span_force) * d["slope_weights"]
    coupling = ca.mtimes(d["lateral_slopes"], slopes * ca.repmat(point_force, 1, 2))

    station = ca.mtimes(d["lateral_station_shapes_t"], lat)  # stations x 2: v, w
    radius = radial_displacement(station[:, 0], station[:, 1], ca.sqrt)
    contact = hertz_force(
        radius, clearance, d["hertz_stiffness_n_m1_5"], ca.if_else, ca.fmax, ca.sqrt
    )
    wall = ca.repmat(contact / radius, 1, 2) * station
    wall_force = ca.mtimes(d["lateral_station_shapes"], wall)

    torque = d["torque_on_bit_n_m"] / 2
    g = d["lateral_torque"]
    twist = ca.horzcat(ca.mtimes(g, lat[:, 1]), ca.mtimes(lat[:, 0].T, g).T)
    omega = 2 * np.pi * d["rotary_speed_rpm"] / 60
    forcing = omega**2 * ca.mtimes(
        d["lateral_eccentric_load"], ca.horzcat(ca.cos(omega * t), ca.sin(omega * t))
    )
    lateral = (
        forcing
        - ca.mtimes(d["lateral_stiffness"], lat)
        - ca.mtimes(d["lateral_damping"], lat_d)
        - torque * twist
        - coupling
        - wall_force
    )
    vard = d["vard_force_amplitude_n"] * ca.sin(2 * np.pi * d["vard_frequency_hz"] * t)
    axial = (
        vard * d["axial_vard"]
        - ca.mtimes(d["axial_stiffness"], a)
        - ca.mtimes(d["axial_damping"], ad)
        - ca.mtimes(d["axial_span_stretch"], foreshortening / d["span_compliance"])
    )
    axial_acc = ca.mtimes(d["axial_mass_inverse"], axial)
    lateral_acc = ca.mtimes(d["lateral_mass_inverse"], lateral)
    return ca.vertcat(axial_acc, lateral_acc[:, 0], lateral_acc[:, 1])

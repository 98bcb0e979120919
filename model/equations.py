"""Lagrange's equations of the reduced model, from its energies.

Generalized coordinates q = [a; b; c]: axial modal coordinates a (eigenmodes, then the
VARD correction mode), lateral modal coordinates b (plane v) and c (plane w), with
u = U a, v = Y b, w = Y c. From MODEL.md:

  T = 1/2 a_t' Ma a_t + 1/2 b_t' Ml b_t + 1/2 c_t' Ml c_t
  V = 1/2 a' Ka a + 1/2 b' Kl b + 1/2 c' Kl c + 1/2 T_b b' G c
      + sum_spans [stretch_j F_j + F_j^2 / 2] / C_j - g' b

The last line is 1/2 int EA eps^2 with eps = u_s + (v_s^2 + w_s^2)/2 less its linear
part, with the axial field inside each span condensed statically: the span's axial force
is uniform, N_j = (stretch_j + F_j) / C_j, where stretch_j = u(top) - u(bottom) from the
axial modes, F_j = int_span (v_s^2 + w_s^2)/2 ds the foreshortening of its deflection and
C_j = int_span ds/EA (+ 1/k_ss) its compliance. Pointwise strain with a few long axial
modes would lock (a deflected span could not shorten, and would stiffen spuriously); the
local axial field it leaves out equilibrates at hundreds of hertz. Each span's
shortening is carried to the rest of the string by its axial correction mode.
g is the generalized lateral gravity load of an inclined hole, -sin(alpha) int w_b Y
(toward the low side, -v; zero in a vertical well).
  D = 1/2 a_t' Ca a_t + 1/2 b_t' Cl b_t + 1/2 c_t' Cl c_t   (mud and shock-sub dashpot)

and the generalized forces of the VARD force, the rotating mass eccentricity and the
Hertzian wellbore contact at the stations. T is free of q and M constant, so Lagrange's
equations are M q_tt = f with f = -dV/dq - dD/dq_t + Q: written out by hand in
`_forces` (one pass of dense products, the cost of every IDAS residual), checked
against CasADi's derivatives of T and V in the tests; IDAS integrates q_tt = M^-1 f (M^-1
from the reduction, part of the data). T and V also give the energy and the linearized
stiffness and mass (natural frequencies).
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from model.contact import hertz_energy, hertz_force, radial_displacement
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
    dae: dict  # {"x", "p", "t", "ode"} for casadi.integrator
    energy: ca.Function  # (q, qd, data) -> mechanical energy, J
    linear: ca.Function  # (q, data) -> (stiffness, mass) of the model linearized at q
    static_force: ca.Function  # (q, data) -> generalized forces at rest, unexcited
    static_jacobian: ca.Function  # (q, data) -> d static_force / dq
    supports: ca.Function  # (q, data) -> support side forces (N), span axial forces (N)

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

# Reduced data used only by the static outputs (side forces at the supports).
STATIC_NAMES = (
    "support_stiffness",
    "support_slope_below",
    "support_slope_above",
    "support_torque",
    "support_gravity",
    "support_station_shapes",
)

OPERATION_NAMES = (
    "torque_on_bit_n_m",
    "rotary_speed_rpm",
    "vard_force_amplitude_n",
    "vard_frequency_hz",
    "hertz_stiffness_n_m1_5",
    "station_clearance_m",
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
        "lateral_gravity_load",
        *STATIC_NAMES,
    ]
    n_st = layout.station_count
    shapes = {k: reduced_shapes[k] for k in names}
    shapes.update({k: reduced_shapes[v][::-1] for k, v in TRANSPOSED.items()})
    names += list(TRANSPOSED)
    shapes.update({k: (1, 1) for k in OPERATION_NAMES})
    shapes["hertz_stiffness_n_m1_5"] = shapes["station_clearance_m"] = (n_st, 1)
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
        - ca.dot(d["lateral_gravity_load"], b)
    )
    clearance = d["station_clearance_m"]
    span_sum_dm = ca.sparsify(ca.DM(span_sum))
    axial_force, lateral_force = _forces(d, span_sum_dm, clearance, q, qd, t, na, nl, True)
    acceleration = ca.vertcat(
        ca.mtimes(d["axial_mass_inverse"], axial_force),
        ca.vec(ca.mtimes(d["lateral_mass_inverse"], lateral_force)),
    )
    ode = ca.vertcat(qd, acceleration)
    x = ca.vertcat(q, qd)
    dae = {"x": x, "p": data, "t": t, "ode": ode}
    zero = SYM.zeros(nq)
    static_axial, static_lateral = _forces(d, span_sum_dm, clearance, q, zero, 0, na, nl, False)
    static_force = ca.vertcat(static_axial, ca.vec(static_lateral))
    station = ca.mtimes(d["lateral_station_shapes_t"], ca.horzcat(b, c))
    radius = radial_displacement(station[:, 0], station[:, 1], ca.sqrt)
    hertz = hertz_energy(
        radius, clearance, d["hertz_stiffness_n_m1_5"], ca.if_else, ca.fmax, ca.sqrt
    )
    stiffness = ca.hessian(potential + ca.sum1(hertz), q)[0]
    mass = ca.hessian(kinetic, qd)[0]
    return Equations(
        data_names=tuple(names),
        data_shapes=tuple(shapes[k] for k in names),
        axial_count=na,
        lateral_count=nl,
        station_span=layout.station_span,
        dae=dae,
        energy=ca.Function(
            "energy", [q, qd, data], [kinetic + potential], ["q", "qd", "data"], ["e"]
        ),
        linear=ca.Function(
            "linear", [q, data], [stiffness, mass], ["q", "data"], ["stiffness", "mass"]
        ),
        static_force=ca.Function("static_force", [q, data], [static_force], ["q", "data"], ["f"]),
        static_jacobian=ca.Function(
            "static_jacobian", [q, data], [ca.jacobian(static_force, q)], ["q", "data"], ["j"]
        ),
        supports=_support_reactions(d, data, span_sum_dm, clearance, q, na, nl),
    )


def _forces(d: dict, span_sum, clearance, q, qd, t, na: int, nl: int, excited: bool):
    """f = -dV/dq - dD/dq_t + Q: the generalized forces of MODEL.md written out, not
    differentiated; axial (na) and lateral (nl x 2, the planes as columns).

    A test checks them against CasADi's derivatives of the energies. The two lateral planes
    share every matrix, so they are carried as one n x 2 block B = [b c]; the shape
    matrices come in the data also transposed, so no matrix is transposed at run time.
    `span_sum` (spans x points, sparse) sums a span's quadrature points; `clearance` is
    every station's radial clearance, m (data). `excited=False` leaves out the VARD force and the
    rotating mass eccentricity (the static state's forces, with qd = 0).
    """
    a, ad = q[:na], qd[:na]
    lat = ca.horzcat(q[na : na + nl], q[na + nl :])  # B = [b c]
    lat_d = ca.horzcat(qd[na : na + nl], qd[na + nl :])
    span_force, slopes, foreshortening = _span_forces(d, span_sum, a, lat)
    point_force = ca.mtimes(span_sum.T, span_force) * d["slope_weights"]
    coupling = ca.mtimes(d["lateral_slopes"], slopes * ca.repmat(point_force, 1, 2))

    station = ca.mtimes(d["lateral_station_shapes_t"], lat)  # stations x 2: v, w
    wall = _station_wall_forces(d, station, clearance)
    wall_force = ca.mtimes(d["lateral_station_shapes"], wall)

    torque = d["torque_on_bit_n_m"] / 2
    g = d["lateral_torque"]
    twist = ca.horzcat(ca.mtimes(g, lat[:, 1]), ca.mtimes(lat[:, 0].T, g).T)
    load = ca.horzcat(d["lateral_gravity_load"], ca.DM.zeros(nl, 1))  # toward the low side
    axial_load = 0
    if excited:  # the rotating mass eccentricity and the VARD force
        omega = 2 * np.pi * d["rotary_speed_rpm"] / 60
        rotating = ca.horzcat(ca.cos(omega * t), ca.sin(omega * t))
        load = omega**2 * ca.mtimes(d["lateral_eccentric_load"], rotating) + load
        vard = d["vard_force_amplitude_n"] * ca.sin(2 * np.pi * d["vard_frequency_hz"] * t)
        axial_load = vard * d["axial_vard"]
    lateral = (
        load
        - ca.mtimes(d["lateral_stiffness"], lat)
        - ca.mtimes(d["lateral_damping"], lat_d)
        - torque * twist
        - coupling
        - wall_force
    )
    axial = (
        axial_load
        - ca.mtimes(d["axial_stiffness"], a)
        - ca.mtimes(d["axial_damping"], ad)
        - ca.mtimes(d["axial_span_stretch"], foreshortening / d["span_compliance"])
    )
    return axial, lateral


def _span_forces(d: dict, span_sum, a, lat):
    """Each span's axial force from the coupling, N_j = (s_j + F_j) / C_j (N), the slopes
    v_s, w_s at the quadrature points (points x 2) and the foreshortenings F_j (m)."""
    slopes = ca.mtimes(d["lateral_slopes_t"], lat)
    weighted = d["slope_weights"] * ca.sum2(slopes**2) / 2
    foreshortening = ca.mtimes(span_sum, weighted)  # F_j
    stretch = ca.mtimes(d["axial_span_stretch"].T, a)  # s_j
    return (stretch + foreshortening) / d["span_compliance"], slopes, foreshortening


def _station_wall_forces(d: dict, station, clearance):
    """The wall's Hertz force on the string at every station (stations x 2, v and w, N,
    toward the axis) from the stations' displacements (stations x 2, m)."""
    radius = radial_displacement(station[:, 0], station[:, 1], ca.sqrt)
    contact = hertz_force(
        radius, clearance, d["hertz_stiffness_n_m1_5"], ca.if_else, ca.fmax, ca.sqrt
    )
    return ca.repmat(contact / radius, 1, 2) * station


def _support_reactions(d: dict, data, span_sum, clearance, q, na: int, nl: int):
    """(q, data) -> side force (N) at the bit and every stabilizer, and each span's axial
    force from the coupling N_j (N, `_span_forces`).

    The reaction of support i on the string is the static equilibrium residual in the
    direction of its support function eta_i (virtual work; model.lateral):
    R_i = int (EI v'' eta'' + (N0 + N_j) v' eta') + T_b/2 int (eta' w'' - w' eta'')
    - int q_gravity eta - sum_stations F_wall,v eta (the wall's force on the string, toward
    the axis: `wall` below is its opposite). The side force the string exerts on
    the wall there is -R_i, positive toward the high side (+v).
    """
    a, lat = q[:na], ca.horzcat(q[na : na + nl], q[na + nl :])
    span_force, _, _ = _span_forces(d, span_sum, a, lat)
    b, c = lat[:, 0], lat[:, 1]
    below = ca.vertcat(0, span_force)  # the span below each support (none under the bit)
    above = ca.vertcat(span_force, 0)  # the span above it (none above the top stabilizer)
    wall = _station_wall_forces(d, ca.mtimes(d["lateral_station_shapes_t"], lat), clearance)
    reaction = (
        ca.mtimes(d["support_stiffness"].T, b)
        + below * ca.mtimes(d["support_slope_below"].T, b)
        + above * ca.mtimes(d["support_slope_above"].T, b)
        + d["torque_on_bit_n_m"] / 2 * ca.mtimes(d["support_torque"].T, c)
        - d["support_gravity"]
        + ca.mtimes(d["support_station_shapes"], wall[:, 0])
    )
    return ca.Function(
        "supports",
        [q, data],
        [-reaction, span_force],
        ["q", "data"],
        ["side_force_n", "span_axial_force_n"],
    )

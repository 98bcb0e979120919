"""The static state in an inclined hole (MODEL.md, 'Directional wells').

The equilibrium of the reduced model under the lateral gravity load, the nonlinear strain
(each span's axial force from the coupling) and the Hertz wall force: f(q) = 0 for the
written-out generalized forces at rest and unexcited (`Equations.static_force`), solved by
Newton's method with CasADi's exact Jacobian and a backtracking line search on |f|. In a
vertical well the load is zero and so is the state, exactly. The transient starts from it,
and the natural frequencies are those of the model linearized about it. The bit tilt of
the `static` block is the first span's slope in local equilibrium (model.tilt) with the
static state's loads on it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from documents.heights import boundaries, height, support_heights
from documents.loading import CaseError
from documents.results.simulation import SpanStatic, StaticState, SupportForce
from model.build import BuiltModel
from model.contact import hertz_force, radial_displacement
from model.equations import Equations
from model.layout import G
from model.parameters import station_contact, unpack
from model.tilt import bit_tilt

MAX_ITERATIONS = 60
MAX_HALVINGS = 40
RESIDUAL_TOLERANCE = 1e-10  # |f| relative to the gravity load's


class StaticStateError(CaseError):
    """No static state was found; str names the field and says why."""


@dataclass(frozen=True)
class Equilibrium:
    """The static state: generalized coordinates q (m, modal) and the Newton iterations."""

    q: np.ndarray
    iterations: int


def solve_static(
    model: BuiltModel, data: np.ndarray, inclination_deg: float, start: np.ndarray | None = None
) -> Equilibrium:
    """The static equilibrium q of the reduced model for packed data, from q = 0 or from
    `start` (a nearby state); StaticStateError if Newton's method does not converge
    (`solve_equilibrium`)."""
    return solve_equilibrium(model.equations, data, inclination_deg, start)


def solve_equilibrium(
    eq: Equations, data: np.ndarray, inclination_deg: float, start: np.ndarray | None = None
) -> Equilibrium:
    """The static equilibrium q of equations `eq` for their packed data, from q = 0 or from
    `start`; StaticStateError if Newton's method does not converge.

    Damped Newton with Deuflhard's natural monotonicity test: a step length is accepted
    when the simplified Newton step at the trial point (the same Jacobian) is shorter than
    the Newton step. Unlike |f|, this is blind to the scales of the coordinates: the stiff
    axial coordinates' residual jumps when a span sags before they follow it, and a wall
    entered too deep is backed out of.
    """
    q = np.zeros(eq.coordinate_count)
    force = _residual(eq, q, data)
    scale = float(np.linalg.norm(force))  # at q = 0 the residual is the gravity load
    if scale == 0.0:
        return Equilibrium(q, 0)
    if start is not None:
        q, force = start.copy(), _residual(eq, start, data)
        if np.linalg.norm(force) <= RESIDUAL_TOLERANCE * scale:
            return Equilibrium(q, 0)
    for iteration in range(1, MAX_ITERATIONS + 1):
        lu = scipy.linalg.lu_factor(eq.static_jacobian(q=q, data=data)["j"].full())
        step = scipy.linalg.lu_solve(lu, -force)
        size = float(np.linalg.norm(step))
        length = 1.0
        for _ in range(MAX_HALVINGS):
            trial = q + length * step
            trial_force = _residual(eq, trial, data)
            simplified = scipy.linalg.lu_solve(lu, -trial_force)
            if (
                np.isfinite(trial_force).all()
                and np.linalg.norm(simplified) <= (1 - length / 4) * size
            ):
                break
            length /= 2
        else:
            raise _failure(inclination_deg, "no step length reduces the Newton step", force, scale)
        q, force = trial, trial_force
        if np.linalg.norm(force) <= RESIDUAL_TOLERANCE * scale:
            return Equilibrium(q, iteration)
    raise _failure(inclination_deg, f"no convergence in {MAX_ITERATIONS} iterations", force, scale)


def _residual(eq, q: np.ndarray, data: np.ndarray) -> np.ndarray:
    return eq.static_force(q=q, data=data)["f"].full().ravel()


def _failure(inclination_deg: float, why: str, force: np.ndarray, scale: float):
    return StaticStateError.at(
        ("wellbore", "inclination_deg"),
        f"no static state found at {inclination_deg:g} degrees "
        f"({why}; residual {np.linalg.norm(force) / scale:.1e} of the gravity load)",
        "no_static_state",
    )


def state_field(eq: Equations, reduced: dict, q: np.ndarray) -> np.ndarray:
    """The state q as a field: its axial coordinates, then v and w in the lateral Ritz space."""
    na, nl, basis = eq.axial_count, eq.lateral_count, reduced["lateral_basis"]
    return np.concatenate([q[:na], basis @ q[na : na + nl], basis @ q[na + nl :]])


def modal_state(eq: Equations, reduced: dict, field: np.ndarray) -> np.ndarray:
    """The modal coordinates nearest (least squares) to a `state_field` on this basis."""
    na, basis = eq.axial_count, reduced["lateral_basis"]
    n = basis.shape[0]
    v, w = field[na : na + n], field[na + n :]
    lateral = np.linalg.lstsq(basis, np.column_stack([v, w]), rcond=None)[0]
    return np.concatenate([field[:na], lateral[:, 0], lateral[:, 1]])


def static_state(
    model: BuiltModel,
    p: np.ndarray,
    data: np.ndarray,
    reduced: dict,
    equilibrium: Equilibrium,
    stations: tuple[np.ndarray, np.ndarray],
) -> StaticState:
    """The `static` block of a result: side forces, bit tilt, sag, resting force, hook load;
    `stations` are the static displacement v (m) and Hertz force (N) of every station
    (`station_state`)."""
    eq, lay = model.equations, model.layout
    values = unpack(lay, p)
    q = equilibrium.q
    supports = eq.supports(q=q, data=data)
    heights = reduced["support_heights_m"].ravel()
    side_forces = supports["side_force_n"].full().ravel()
    station_v, force = stations
    spans = []
    for j in range(lay.span_count):
        mine = eq.station_span == j
        sag = float(max(0.0, -station_v[mine].min())) if mine.any() else 0.0
        spans.append(
            SpanStatic(span=j, max_sag_m=sag, resting_wall_force_n=float(force[mine].sum()))
        )
    heights = np.concatenate([heights, station_heights(model, p)])
    shape = np.concatenate([np.zeros(lay.span_count + 1), station_v])
    order = np.argsort(heights, kind="stable")
    alpha = float(values["inclination_deg"][0])
    lengths = np.asarray(values["lengths_m"], dtype=float)
    rho_m = float(values["mud_density_kg_m3"][0])
    weight = sum(
        (sec.density_kg_m3 - rho_m) * G * sec.steel_area_m2 * length
        for sec, length in zip(lay.sections, lengths, strict=True)
    )
    return StaticState(
        inclination_deg=alpha,
        supports=[
            SupportForce(height_m=float(h), side_force_n=float(f))
            for h, f in zip(heights[: lay.span_count + 1], side_forces, strict=True)
        ],
        bit_tilt_rad=recovered_bit_tilt(model, p, data, reduced, q) if alpha > 0 else 0.0,
        spans=spans,
        resting_wall_force_n=float(sum(s.resting_wall_force_n for s in spans)),
        hook_load_n=float(weight * np.cos(np.radians(alpha)) - values["weight_on_bit_n"][0]),
        newton_iterations=equilibrium.iterations,
        shape_heights_m=heights[order].tolist(),
        shape_high_side_m=shape[order].tolist(),
    )


def station_heights(model: BuiltModel, p: np.ndarray) -> np.ndarray:
    """Height above the bit (m) of every contact station (regular, then window)."""
    lay = model.layout
    values = unpack(lay, p)
    lengths = np.asarray(values["lengths_m"], dtype=float)
    bounds = boundaries(lengths)
    supports = np.array(support_heights(lay.stabilizers, lengths), dtype=float)
    span = lay.station_span[len(lay.stations) :]
    xi = np.asarray(values["window_xi"], dtype=float)
    regular = [height(lengths, bounds, s.component, s.fraction) for s in lay.stations]
    return np.concatenate([regular, supports[span] + xi * (supports[span + 1] - supports[span])])


def station_state(model: BuiltModel, p: np.ndarray, q: np.ndarray, reduced: dict) -> tuple:
    """Displacement v (m, toward the high side) and Hertz force (N) at every station."""
    v, w, force = _stations(model.equations, model.layout, p, q, reduced)
    return v, force


def _stations(eq: Equations, layout, p: np.ndarray, q: np.ndarray, reduced: dict) -> tuple:
    """Displacements v, w (m) and Hertz force (N) at every station of equations `eq`."""
    na, nl = eq.axial_count, eq.lateral_count
    shapes = reduced["lateral_station_shapes"]
    v, w = shapes.T @ q[na : na + nl], shapes.T @ q[na + nl :]
    hertz, clearance = station_contact(layout, p)
    return v, w, hertz_force(radial_displacement(v, w), clearance, hertz)


def recovered_bit_tilt(
    model: BuiltModel, p: np.ndarray, data: np.ndarray, reduced: dict, q: np.ndarray
) -> float:
    """The bit tilt (rad) of the static state q: the slope at the bit of span 0 in local
    equilibrium (model.tilt) with the state's bit side force, span axial force and wall
    forces on the span."""
    eq = model.equations
    supports = eq.supports(q=q, data=data)
    v, w, force = _stations(eq, model.layout, p, q, reduced)
    first = eq.station_span == 0
    wall = -force * v / radial_displacement(v, w)  # the wall's force on the string, high side
    return bit_tilt(
        model.layout,
        unpack(model.layout, p),
        float(supports["side_force_n"][0]),
        float(supports["span_axial_force_n"][0]),
        station_heights(model, p)[first],
        wall[first],
    )

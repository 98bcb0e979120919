"""The design constraints in CasADi: resonance margins, bit-force floor, support spacing,
and the window of the static bit side force (the BHA's tendency in an inclined hole).

Everything here comes from the reduced model alone, without time integration, with exact
derivatives in the design (stabilizer positions through the mode shapes, by the
reduction's Newton step): the natural frequencies and their margins to the excitations,
the support heights, and the steady VARD harmonic of the bit force from the linear
frequency response of the reduced axial model (MODEL.md: within 5 % of the FE bar's; every
design the optimizer reports is checked on its full simulation). The objective, the
severity, lives in `optimizer.search` (a surrogate of full simulations).

Resonance margins are disjunctive (a frequency may sit below or above an excitation): each
IPOPT run fixes every margin's side to where its start lies (`sides`), and the starts
cover the combinations.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import casadi as ca
import numpy as np

from model.build import BuiltModel, built_model
from model.margins import MarginPair, margin_pairs
from model.outputs import distinct_indices, lateral_stiffness
from model.parameters import unpack
from model.reduction import Reducer, guess_vector, numeric_eigen, refined_eigenpairs
from model.static import solve_static
from optimizer.design import DesignVariable, parameters_at


class Guess(ca.Callback):
    """Numeric solutions at p of equations an MX Newton step then refines (p -> outputs of
    `sizes`), computed once per p (IPOPT asks g, then its Jacobian, at one point).

    Its Jacobian is declared zero: a Newton step's derivative with respect to its start is
    I - J^-1 dr/dz = 0 at a converged start, so the refined solution has the exact
    implicit-function derivative whatever this callback claims. Subclasses `solve` at p.
    """

    def __init__(self, name: str, size: int, sizes: tuple[int, ...]):
        ca.Callback.__init__(self)
        self.size, self.sizes = size, sizes
        self.last = None  # (p, outputs) of the latest call
        self.construct(name, {})

    def solve(self, p: np.ndarray) -> list[np.ndarray]:
        raise NotImplementedError

    def get_n_in(self):
        return 1

    def get_n_out(self):
        return len(self.sizes)

    def get_sparsity_in(self, i):
        return ca.Sparsity.dense(self.size, 1)

    def get_sparsity_out(self, i):
        return ca.Sparsity.dense(self.sizes[i], 1)

    def eval(self, arg):
        p = np.asarray(arg[0]).ravel()
        if self.last is None or not np.array_equal(self.last[0], p):
            self.last = (p.copy(), self.solve(p))
        return self.last[1]

    def has_jacobian(self):
        return True

    def get_jacobian(self, name, inames, onames, opts):
        ins = [ca.MX.sym("p", self.size)] + [
            ca.MX.sym(f"o{i}", n) for i, n in enumerate(self.sizes)
        ]
        outs = [ca.MX(ca.Sparsity(n, self.size)) for n in self.sizes]
        return ca.Function(name, ins, outs, inames, onames)


class EigenGuess(Guess):
    """Numeric eigensolutions of both Ritz spaces at p, the start of the reduction's step."""

    def __init__(self, reducer: Reducer, size: int):
        self.reducer = reducer
        sizes = (reducer.reduce.size1_in(1), reducer.reduce.size1_in(2))
        super().__init__("eigen_guess", size, sizes)

    def solve(self, p):
        g = self.reducer.guesses(p)
        return [g["lateral_guess"], g["axial_guess"]]


class StaticGuess(Guess):
    """The numeric static state q* at p (model.static), and the lowest `count` lateral
    eigenpairs of the model linearized there: the starts of Newton steps in MX (the step
    q* - J^-1 f(q*) has the implicit-function derivative -J^-1 df/dp)."""

    def __init__(self, model: BuiltModel, size: int, inclination_deg: float, count: int):
        self.model, self.inclination, self.count = model, inclination_deg, count
        eq = model.equations
        sizes = (eq.coordinate_count, count * (2 * eq.lateral_count + 1))
        super().__init__("static_guess", size, sizes)

    def solve(self, p):
        eq = self.model.equations
        data, _ = self.model.data(p)
        q = solve_static(self.model, data, self.inclination).q
        linear = eq.linear(q=q, data=data)
        na = eq.axial_count
        k = lateral_stiffness(linear["stiffness"].full(), na)
        lam, phi = numeric_eigen(k, linear["mass"].full()[na:, na:], self.count)
        return [q, guess_vector(lam, phi)]


@dataclass(frozen=True)
class StaticExpressions:
    """The static state of an inclined hole at the case's resolution, as expressions of p:
    the bit side force (N) and the lateral natural frequencies about it (Hz, ascending)."""

    bit_side_force: ca.MX
    lateral_hz: ca.MX
    keep: list


def static_expressions(request, p, p0: np.ndarray, count: int) -> StaticExpressions:
    """One Newton step of the static equilibrium from the numeric state q*, and one of
    each of the `count` lowest lateral eigenpairs of the model linearized there, from the
    numeric ones: their derivatives are the exact ones through the static solve. At the
    case's own resolution (a second built model of the same structure, so the same p):
    the figures its simulation reports."""
    full = built_model(request.case)
    eigen = EigenGuess(full.reducer, p0.size)
    static = StaticGuess(full, p0.size, request.case.wellbore.inclination_deg, count)
    g_l, g_a = eigen(p)
    reduced = full.reducer.reduce(p=p, lateral_guess=g_l, axial_guess=g_a)
    values = unpack(full.layout, p)
    eq = full.equations
    data = eq.pack_symbolic(reduced, {k: values[k] for k in eq.data_names if k in values})
    start, lateral_guess = static(p)
    force = eq.static_force(q=start, data=data)["f"]
    state = start - ca.solve(eq.static_jacobian(q=start, data=data)["j"], force)
    side = eq.supports(q=state, data=data)["side_force_n"][0]
    linear = eq.linear(q=state, data=data)
    na = eq.axial_count
    k = lateral_stiffness(linear["stiffness"], na, ca.solve)
    _, lam = refined_eigenpairs(k, linear["mass"][na:, na:], lateral_guess, count)
    return StaticExpressions(side, ca.sqrt(lam) / (2 * np.pi), [eigen, static])


@dataclass(frozen=True)
class Margin:
    """A resonance margin (model.margins) and where its natural frequency stands in the
    `frequencies` output (axial first; a stacked problem's samples one after the other)."""

    pair: MarginPair
    natural: int


@dataclass
class DesignProblem:
    """Built functions of one request over the physical design x (no time integration)."""

    variables: list[DesignVariable]
    margins: list[Margin]
    modal: ca.Function  # x -> frequencies (Hz), margin gaps, spacing (m), amplitude (N)
    constraints: ca.Function  # (x, sides) -> scaled constraints, >= 0 where met
    margin: float  # the required resonance margin (ratio)
    amplitude_floor_n: float | None  # the least bit dynamic amplitude, N
    spacing_m: float  # the least support spacing, m
    side_force_window: tuple  # (least, largest) bit side force, N; None where open
    keep: list  # the callbacks must outlive the functions that call them


def _frequencies(reduced: dict, modes: int, axial_eigen: int):
    """First `modes` axial and lateral natural frequencies (Hz) of the reduced model."""
    ax = ca.sqrt(ca.diag(reduced["axial_stiffness"])[: min(modes, axial_eigen)]) / (2 * np.pi)
    lat = ca.sqrt(ca.diag(reduced["lateral_stiffness"])[:modes]) / (2 * np.pi)
    return ax, lat


def bit_amplitude(reduced: dict, values: dict, vard_hz):
    """Steady VARD harmonic of the bit force k_rock |u(0)| (N): linear frequency response
    of the reduced axial model, (K - w^2 M + i w C) a = F_V f_V."""
    k, m, c = (reduced[f"axial_{n}"] for n in ("stiffness", "mass", "damping"))
    w = 2 * np.pi * vard_hz
    dynamic = k - w**2 * m
    system = ca.blockcat([[dynamic, -w * c], [w * c, dynamic]])
    load = values["vard_force_amplitude_n"] * reduced["axial_vard"]
    a = ca.solve(system, ca.vertcat(load, ca.MX.zeros(load.shape[0])))
    n = k.shape[0]
    bit = reduced["axial_bit"]
    response = ca.vertcat(ca.dot(bit, a[:n]), ca.dot(bit, a[n:]))
    return values["formation_axial_stiffness_n_m"] * ca.sqrt(ca.sumsqr(response) + 1e-12)


def build_problem(model: BuiltModel, request, p0: np.ndarray, variables) -> DesignProblem:
    """Build the constraint functions of a request over a built model (once per request)."""
    cons = request.constraints
    values = unpack(model.layout, p0)
    x = ca.MX.sym("x", len(variables))
    p = parameters_at(variables, ca.DM(p0), x)
    guess = EigenGuess(model.reducer, p0.size)
    g_l, g_a = guess(p)
    reduced = model.reducer.reduce(p=p, lateral_guess=g_l, axial_guess=g_a)
    symbolic = unpack(model.layout, p)

    ax, lat = _frequencies(reduced, cons.resonance_modes, model.resolution.axial_modes)
    inclined = request.case.wellbore.inclination_deg > 0
    static = None
    if inclined or cons.bit_side_force_n is not None:
        static = static_expressions(request, p, p0, 2 * cons.resonance_modes)
    if inclined:  # lateral frequencies about the state resting on the low side
        baseline = np.array([v.baseline for v in variables])
        at_baseline = ca.Function("lateral_hz", [x], [static.lateral_hz])(baseline)
        lat = static.lateral_hz[
            distinct_indices(at_baseline.full().ravel())[: cons.resonance_modes]
        ]
    freqs = ca.vertcat(ax, lat)
    rpm = float(values["rotary_speed_rpm"][0])
    has_vard = model.layout.vard_tool is not None
    excites = has_vard and float(values["vard_force_amplitude_n"][0]) > 0  # as the results
    vard = symbolic["vard_frequency_hz"]
    margins = [
        Margin(pair, pair.mode - 1 + (ax.shape[0] if pair.family == "lateral" else 0))
        for pair in margin_pairs(ax.shape[0], lat.shape[0], cons.rotary_harmonics, excites)
    ]
    # (factor f_n - f_e) / (factor f_n), by margin: side * gap >= margin
    gaps = ca.vertcat(*[m.pair.gap(freqs[m.natural], rpm, vard) for m in margins])
    amplitude = bit_amplitude(reduced, symbolic, vard) if has_vard else ca.MX(0)

    sides = ca.MX.sym("sides", len(margins))  # +1: natural above its excitation, -1 below
    g = [sides * gaps - cons.resonance_margin]
    if cons.min_bit_dynamic_amplitude_n:
        g.append(amplitude / cons.min_bit_dynamic_amplitude_n - 1)
    supports = reduced["support_heights_m"]
    spacing = supports[1:] - supports[:-1]
    g.append(spacing / cons.min_stabilizer_spacing_m - 1)
    window, keep = (None, None), [guess] + ([] if static is None else static.keep)
    side = ca.MX(0) if static is None else static.bit_side_force
    if cons.bit_side_force_n is not None:
        window = (cons.bit_side_force_n.min, cons.bit_side_force_n.max)
        g.append(side_force_slack(side, window))
    constraints = ca.Function("constraints", [x, sides], [ca.vertcat(*g)], ["x", "sides"], ["g"])
    modal = ca.Function(
        "modal",
        [x],
        [freqs, gaps, spacing, amplitude, side],
        ["x"],
        MODAL_OUTPUTS,
    )
    return DesignProblem(
        variables,
        margins,
        modal,
        constraints,
        cons.resonance_margin,
        cons.min_bit_dynamic_amplitude_n,
        cons.min_stabilizer_spacing_m,
        window,
        keep,
    )


MODAL_OUTPUTS = ["frequencies", "gaps", "spacing", "amplitude", "bit_side_force"]


def side_force_slack(side, window: tuple):
    """Scaled slack of the bit side force in its window (>= 0 where met; numbers or MX):
    per kN, or per the window's larger bound."""
    low, high = window
    scale = max(1e3, *(abs(b) for b in window if b is not None))
    parts = ([(side - low) / scale] if low is not None else []) + (
        [(high - side) / scale] if high is not None else []
    )
    return ca.vertcat(*parts) if isinstance(side, ca.MX) else np.array(parts)


def stacked_problem(problems: list[DesignProblem]) -> DesignProblem:
    """One problem whose constraints are those of every problem at once (the margins of
    every uncertainty sample, each with its own sides): its outputs are stacked."""
    first = problems[0]
    x = ca.MX.sym("x", len(first.variables))
    outs = [p.modal(x=x) for p in problems]
    names = MODAL_OUTPUTS
    modal = ca.Function(
        "modal", [x], [ca.vertcat(*[o[k] for o in outs]) for k in names], ["x"], names
    )
    # each sample's margins index its own block of the stacked frequencies
    counts = [p.modal.size1_out("frequencies") for p in problems]
    margins = [
        replace(m, natural=m.natural + offset)
        for p, offset in zip(problems, np.cumsum([0, *counts[:-1]]), strict=True)
        for m in p.margins
    ]
    sizes = [len(p.margins) for p in problems]
    sides = ca.MX.sym("sides", sum(sizes))
    parts = ca.vertsplit(sides, np.cumsum([0, *sizes]).tolist())
    g = ca.vertcat(
        *[p.constraints(x=x, sides=s)["g"] for p, s in zip(problems, parts, strict=True)]
    )
    constraints = ca.Function("constraints", [x, sides], [g], ["x", "sides"], ["g"])
    return DesignProblem(
        first.variables,
        margins,
        modal,
        constraints,
        first.margin,
        first.amplitude_floor_n,
        first.spacing_m,
        first.side_force_window,
        [k for p in problems for k in p.keep],
    )

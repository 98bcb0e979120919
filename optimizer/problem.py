"""The design problem in CasADi: contact severity through IDAS, resonance and bit-force constraints.

Objective: `contact_severity_n` over the analysis window, the window integral of the total
Hertzian force (an IDAS quadrature) divided by its length. Gradients are CasADi's exact
derivatives through the modal reduction and IDAS's sensitivities, never finite
differences. Resonance margins are disjunctive (a frequency may sit below or above an
excitation): each start fixes every margin's side to where the start point lies, and the
multi-start covers the combinations (`optimizer.solve`).
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from model.build import BuiltModel
from model.parameters import unpack
from model.reduction import Reducer
from optimizer.design import DesignVariable, parameters_at


class EigenGuess(ca.Callback):
    """Numeric eigensolutions at p, the start of the reduction's Newton step.

    Its Jacobian is declared zero: the step's derivative with respect to its start is
    I - J^-1 dr/dz = 0 at a converged start, so the derivative of the reduced model is the
    exact implicit-function derivative whatever this callback claims.
    """

    def __init__(self, reducer: Reducer, size: int):
        ca.Callback.__init__(self)
        self.reducer, self.size = reducer, size
        self.sizes = (reducer.reduce.size1_in(1), reducer.reduce.size1_in(2))
        self.construct("eigen_guess", {})

    def get_n_in(self):
        return 1

    def get_n_out(self):
        return 2

    def get_sparsity_in(self, i):
        return ca.Sparsity.dense(self.size, 1)

    def get_sparsity_out(self, i):
        return ca.Sparsity.dense(self.sizes[i], 1)

    def eval(self, arg):
        g = self.reducer.guesses(np.asarray(arg[0]).ravel())
        return [g["lateral_guess"], g["axial_guess"]]

    def has_jacobian(self):
        return True

    def get_jacobian(self, name, inames, onames, opts):
        ins = [ca.MX.sym("p", self.size)] + [
            ca.MX.sym(f"o{i}", n) for i, n in enumerate(self.sizes)
        ]
        outs = [ca.MX(ca.Sparsity(n, self.size)) for n in self.sizes]
        return ca.Function(name, ins, outs, inames, onames)


@dataclass(frozen=True)
class Margin:
    """A resonance margin: natural frequency index into `frequencies`, excitation, factor."""

    label: str
    natural: int
    excitation: str  # "vard" or "rotary xk"
    factor: float  # 2 for the parametric margin (f_V against twice a lateral frequency)


@dataclass
class DesignProblem:
    """Built functions of one request: x (physical) -> objective, constraints, outputs."""

    variables: list[DesignVariable]
    margins: list[Margin]
    evaluate: ca.Function  # x -> severity, amplitude, frequencies, gaps, supports
    margin_gaps: ca.Function  # x -> (natural - excitation) / natural; no simulation
    nlp: dict
    keep: list  # the callback must outlive the functions that call it


def _frequencies(reduced: dict, modes: int, axial_eigen: int):
    """First `modes` axial and lateral natural frequencies (Hz) of the reduced model."""
    ax = ca.sqrt(ca.diag(reduced["axial_stiffness"])[: min(modes, axial_eigen)]) / (2 * np.pi)
    lat = ca.sqrt(ca.diag(reduced["lateral_stiffness"])[:modes]) / (2 * np.pi)
    return ax, lat


def _margins(ax_count: int, lat_count: int, harmonics, has_vard: bool) -> list[Margin]:
    rotary = [f"rotary x{k}" for k in harmonics]
    out = []
    for i in range(ax_count):
        for e in (["vard"] if has_vard else []) + rotary:
            out.append(Margin(f"axial {i + 1}", i, e, 1.0))
    for j in range(lat_count):
        for e in rotary:
            out.append(Margin(f"lateral {j + 1}", ax_count + j, e, 1.0))
        if has_vard:
            out.append(Margin(f"lateral {j + 1}", ax_count + j, "vard", 2.0))
    return out


def build_problem(model: BuiltModel, request, p0: np.ndarray, variables) -> DesignProblem:
    """Build the NLP of a request over a built model (once per request)."""
    case, cons = request.case, request.constraints
    sim = case.simulation
    values = unpack(model.layout, p0)
    eq = model.equations
    x = ca.MX.sym("x", len(variables))
    p = parameters_at(variables, ca.DM(p0), x)
    guess = EigenGuess(model.reducer, p0.size)
    g_l, g_a = guess(p)
    data, reduced = model.symbolic_data(p, {"lateral_guess": g_l, "axial_guess": g_a})

    start, end = sim.analysis_start_s, sim.duration_s
    integrator = model.grid_integrator(
        (0.0, start, end), sim.relative_tolerance, sim.absolute_tolerance
    )
    na, nl = eq.axial_count, eq.lateral_count
    seed = float(values["initial_lateral_displacement_m"][0]) * reduced["lateral_seed"]
    x0 = ca.vertcat(ca.MX.zeros(na), seed, ca.MX.zeros(nl + eq.coordinate_count))
    qf = integrator(x0=x0, p=data)["qf"]
    window = qf[:, 2] - qf[:, 1]
    severity = window[0] / (end - start)
    amplitude = 2 / (end - start) * ca.sqrt(window[1] ** 2 + window[2] ** 2 + 1e-12)

    ax, lat = _frequencies(reduced, cons.resonance_modes, model.resolution.axial_modes)
    freqs = ca.vertcat(ax, lat)
    rpm = float(values["rotary_speed_rpm"][0])
    has_vard = model.layout.vard_tool is not None
    vard = unpack(model.layout, p)["vard_frequency_hz"]
    excitation = {f"rotary x{k}": k * rpm / 60 for k in cons.rotary_harmonics}
    margins = _margins(ax.shape[0], lat.shape[0], cons.rotary_harmonics, has_vard)
    gaps = []  # (natural - excitation) / natural, by margin: side * gap >= margin
    for m in margins:
        fn = m.factor * freqs[m.natural]
        fe = vard if m.excitation == "vard" else excitation[m.excitation]
        gaps.append((fn - fe) / fn)
    gaps = ca.vertcat(*gaps)

    params = ca.MX.sym("params", len(margins) + 1)  # margin sides (+1 above, -1 below), scale
    sides, scale = params[: len(margins)], params[-1]
    g = [sides * gaps - cons.resonance_margin]
    if cons.min_bit_dynamic_amplitude_n:
        g.append(amplitude / cons.min_bit_dynamic_amplitude_n - 1)
    supports = reduced["support_heights_m"]
    g.append((supports[1:] - supports[:-1]) / cons.min_stabilizer_spacing_m - 1)
    g = ca.vertcat(*g)

    lower = np.array([v.lower for v in variables])
    span = np.array([v.upper for v in variables]) - lower
    z = ca.MX.sym("z", len(variables))  # scaled design in [0, 1]
    evaluate = ca.Function(
        "evaluate",
        [x],
        [severity, amplitude, freqs, gaps, supports],
        ["x"],
        ["severity", "amplitude", "frequencies", "gaps", "supports"],
    )
    # forward mode: a few design directions through IDAS's forward sensitivities, rather
    # than an adjoint sweep over the thousands of entries of the integrator's data vector;
    # objective and constraints apart, so that the constraints' Jacobian integrates only
    # when a constraint needs the simulation (the bit-force amplitude)
    ad = {"ad_weight": 0, "ad_weight_sp": 0}
    objective = ca.Function("objective", [x], [severity], ad)
    constraints = ca.Function("constraints", [x, params], [g], ad)
    x_z = lower + span * z
    nlp = {"x": z, "p": params, "f": objective(x_z) / scale, "g": constraints(x_z, params)}
    margin_gaps = ca.Function("margin_gaps", [x], [gaps], ["x"], ["gaps"])
    return DesignProblem(variables, margins, evaluate, margin_gaps, nlp, [guess])

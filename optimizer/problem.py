"""The design problem in CasADi: wellbore penetration through IDAS, resonance and bit-force limits.

Objective: a smooth formulation of `contact_severity_n`. The true severity (the mean total
Hertz force of the analysis window) follows impacts, and its pathwise derivative is not the
derivative of its trend (tests/optimizer: central differences do not converge). We minimise
instead the *free-path severity* S: the same window mean of the Hertz force, summed over
the stations, evaluated on the path the string takes when the wall does not push back
(`wall_contact` 0). That path is smooth in the design, and S = 0 exactly when the true
severity is 0 (without contact both paths are the same path), so the designs free of
contact are the same set; among contact designs S measures how far the whirl would go
through the wall (README: how the two rank on grids). The objective is log(1 + S / S_ref),
S_ref the Hertz force of a 1 mm penetration, since S spans many decades.

Gradients are CasADi's exact derivatives through the modal reduction and IDAS's forward
sensitivities, never finite differences. Epigraph form: a variable t >= log(1 + S / S_ref)
is minimised, so that the objective and the bit-force amplitude come from one integration
(IPOPT evaluates the objective and constraints separately). Resonance margins are
disjunctive (a frequency may sit below or above an excitation): each start fixes every
margin's side to where the start point lies, and the multi-start covers the combinations
(`optimizer.solve`).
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
    response: ca.Function  # x -> free-path severity S (N), bit amplitude (N), objective
    modal: ca.Function  # x -> frequencies (Hz), margin gaps, support heights (m); no IDAS
    nlp: dict  # over z = [design scaled to [0, 1]; t], parameters = margin sides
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


REFERENCE_PENETRATION_M = 1e-3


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
    data, reduced = model.symbolic_data(
        p, {"lateral_guess": g_l, "axial_guess": g_a}, wall_contact=False
    )

    start, end = sim.analysis_start_s, sim.duration_s
    integrator = model.grid_integrator(
        (0.0, start, end), sim.relative_tolerance, sim.absolute_tolerance
    )
    na, nl = eq.axial_count, eq.lateral_count
    seed = float(values["initial_lateral_displacement_m"][0]) * reduced["lateral_seed"]
    x0 = ca.vertcat(ca.MX.zeros(na), seed, ca.MX.zeros(nl + eq.coordinate_count))
    qf = integrator(x0=x0, p=data)["qf"]
    window = qf[:, 2] - qf[:, 1]
    severity = window[0] / (end - start)  # free-path severity S, N
    reference = float(np.mean(values["hertz_stiffness_n_m1_5"])) * REFERENCE_PENETRATION_M**1.5
    objective = ca.log1p(severity / reference)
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

    sides = ca.MX.sym("sides", len(margins))  # +1: natural above its excitation, -1 below
    g = [objective, sides * gaps - cons.resonance_margin]
    if cons.min_bit_dynamic_amplitude_n:
        g.append(amplitude / cons.min_bit_dynamic_amplitude_n - 1)
    supports = reduced["support_heights_m"]
    g.append((supports[1:] - supports[:-1]) / cons.min_stabilizer_spacing_m - 1)
    g = ca.vertcat(*g)

    z = ca.MX.sym("z", len(variables))  # unit design coordinates in [0, 1]
    # forward mode: a few design directions through IDAS's forward sensitivities, rather
    # than an adjoint sweep over the thousands of entries of the integrator's data vector
    ad = {"ad_weight": 0, "ad_weight_sp": 0}
    # (t stays outside this function: as its input it would be one more direction)
    constraints = ca.Function("constraints", [x, sides], [g], ad)
    bound = ca.MX.sym("t")  # the epigraph variable
    x_z = ca.vertcat(*[v.physical(z[i]) for i, v in enumerate(variables)])
    g_z = constraints(x_z, sides)
    nlp = {
        "x": ca.vertcat(z, bound),
        "p": sides,
        "f": bound,
        "g": ca.vertcat(bound - g_z[0], g_z[1:]),
    }
    response = ca.Function(
        "response",
        [x],
        [severity, amplitude, objective],
        ["x"],
        ["severity", "amplitude", "objective"],
    )
    modal = ca.Function(
        "modal",
        [x],
        [freqs, gaps, supports],
        ["x"],
        ["frequencies", "gaps", "supports"],
    )
    return DesignProblem(variables, margins, response, modal, nlp, [guess])

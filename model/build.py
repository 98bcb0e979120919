"""Built models, cached per structure: the symbolic work is done once and reused."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from model import compiled
from model.equations import Equations, build_equations
from model.layout import Layout, build_layout
from model.parameters import case_values, pack, unpack
from model.reduction import Reducer, Resolution, build_reducer


@dataclass(frozen=True)
class BuiltModel:
    """Reduction and equations of one structure; every value enters as a parameter."""

    layout: Layout
    resolution: Resolution
    reducer: Reducer
    equations: Equations

    def data(self, p: np.ndarray) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        """Packed integrator data and the reduced model at parameters p."""
        reduced = self.reducer(p)
        values = unpack(self.layout, p)
        operation = {k: np.asarray(values[k]) for k in self.equations.data_names if k in values}
        return self.equations.pack(reduced, operation), reduced

    def symbolic_data(self, p, guesses: dict[str, np.ndarray]):
        """Integrator data and reduced model as CasADi expressions of parameters p (MX).

        `guesses` are the numeric eigensolutions at the point of interest
        (`reducer.guesses`); derivatives with respect to p are exact there.
        """
        reduced = self.reducer.reduce(p=p, **guesses)
        values = unpack(self.layout, p)
        operation = {k: values[k] for k in self.equations.data_names if k in values}
        return self.equations.pack_symbolic(reduced, operation), reduced

    integrators: dict = field(default_factory=dict, compare=False, repr=False)
    residual: dict = field(default_factory=dict, compare=False, repr=False)

    def compiled_residual(self) -> ca.Function | None:
        """The compiled residual once it is ready (model.compiled); None until then."""
        if "compiled" not in self.residual:  # started at the first integration
            self.residual["compiled"] = compiled.compiled_residual(self.equations.dae)
        entry = self.residual["compiled"]
        return None if entry is None else entry.ready()

    def integrator(
        self,
        duration_s: float,
        samples: int,
        rtol: float,
        atol: float,
        max_steps: int = 200_000,
        sensitivities: bool = False,
    ) -> tuple[ca.Function, bool]:
        """IDAS integrator over an output grid of `samples` points in [0, duration_s] (cached),
        and whether it runs the compiled residual. The compiled residual has no derivative
        with respect to the data: `sensitivities=True` (derivatives of the response with
        respect to parameters) gets the interpreted one."""
        function = None if sensitivities else self.compiled_residual()
        key = (duration_s, samples, rtol, atol, max_steps, function is not None)
        if key not in self.integrators:
            opts = {
                "abstol": atol,
                "reltol": rtol,
                "max_num_steps": max_steps,
                "linear_solver": "lapacklu",  # dense LU of the 90 x 90 Newton matrix: the
                # default QR costs a quarter of the compiled integration
            }
            grid = list(np.linspace(0.0, duration_s, samples))
            dae = self.equations.dae if function is None else function
            self.integrators[key] = ca.integrator("drillstring", "idas", dae, 0.0, grid, opts)
        return self.integrators[key], function is not None


def resolution_of(case, layout: Layout) -> Resolution:
    """Mode counts of the case; a Ritz space at least twice the lateral mode count; in an
    inclined hole a lateral correction mode for the static sag under gravity."""
    sim = case.simulation
    spans = layout.span_count
    bubbles = max(8, math.ceil((2 * sim.lateral_modes - spans - 1) / spans))
    return Resolution(
        axial_modes=sim.axial_modes,
        lateral_modes=sim.lateral_modes,
        bubbles=bubbles,
        gauss_order=bubbles + 4,
        gravity_mode=case.wellbore.inclination_deg > 0,
    )


_BUILT: dict[tuple, BuiltModel] = {}


def built_model(case) -> BuiltModel:
    """The built model of a case's structure, built on first use and then reused."""
    layout = build_layout(case)
    resolution = resolution_of(case, layout)
    key = (layout, resolution)  # the structure: frozen, hashable
    if key not in _BUILT:
        _BUILT[key] = _build(layout, resolution)
    return _BUILT[key]


def case_parameters(case, model: BuiltModel) -> np.ndarray:
    return pack(model.layout, case_values(case, model.layout))


def _build(layout: Layout, resolution: Resolution) -> BuiltModel:
    reducer = build_reducer(layout, resolution)
    shapes = {
        reducer.reduce.name_out(i): reducer.reduce.size_out(i)
        for i in range(reducer.reduce.n_out())
    }
    return BuiltModel(
        layout, resolution, reducer, build_equations(layout, shapes, resolution.nonlinear_order)
    )

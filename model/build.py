"""Built models, cached per structure: the symbolic work is done once and reused.

The cache is bounded (model/cache.py): the service sets its limits at process start
(`limit_caches`), and how its models compile (`compile_models`; model/compiled.py); an
evicted model, or integrator, keeps working for a caller holding it, and a rebuild is the
same function (the same numbers)."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import partial

import casadi as ca
import numpy as np

from model import compiled
from model.cache import MIB, CacheLimits, LruCache
from model.compile_options import CompileOptions, options_from_environ
from model.equations import Equations, build_equations
from model.layout import Layout, build_layout
from model.parameters import case_values, pack, unpack
from model.reduction import WINDOW_MODES, Reducer, Resolution, build_reducer

RESTING_BUBBLES = 15  # clamped bubbles per span where one may rest: a long contact's shape


@dataclass(frozen=True)
class BuiltModel:
    """Reduction and equations of one structure; every value enters as a parameter."""

    layout: Layout
    resolution: Resolution
    reducer: Reducer
    equations: Equations

    def data(self, p: np.ndarray, guesses: dict | None = None) -> tuple[np.ndarray, dict]:
        """Packed integrator data and the reduced model at parameters p (`guesses`: the
        Ritz eigensolutions at p, `reducer.guesses`, when known)."""
        reduced = self.reducer(p, guesses)
        return self.equations.pack(reduced, _operation(self.layout, self.equations, p)), reduced

    def symbolic_data(self, p, guesses: dict[str, np.ndarray]):
        """Integrator data and reduced model as CasADi expressions of parameters p (MX).

        `guesses` are the numeric eigensolutions at the point of interest
        (`reducer.guesses`); derivatives with respect to p are exact there.
        """
        reduced = self.reducer.reduce(p=p, **guesses)
        values = unpack(self.layout, p)
        operation = {k: values[k] for k in self.equations.data_names if k in values}
        return self.equations.pack_symbolic(reduced, operation), reduced

    integrators: LruCache[ca.Function] = field(compare=False, repr=False)  # by grid, tolerances
    compile_options: CompileOptions = field(compare=False, repr=False)
    residual: dict = field(default_factory=dict, compare=False, repr=False)

    def compiled_residual(self) -> ca.Function | None:
        """The compiled residual once it is ready (model.compiled); None until then."""
        if "compiled" not in self.residual:  # started at the first integration
            self.residual["compiled"] = compiled.compiled_residual(
                self.equations.dae, self.compile_options
            )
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
        """IDAS integrator over an output grid of `samples` points in [0, duration_s] (cached,
        LRU), and whether it runs the compiled residual. The compiled residual has no
        derivative with respect to the data: `sensitivities=True` (derivatives of the
        response with respect to parameters) gets the interpreted one."""
        function = None if sensitivities else self.compiled_residual()

        def make() -> ca.Function:
            opts = {
                "abstol": atol,
                "reltol": rtol,
                "max_num_steps": max_steps,
                "linear_solver": "lapacklu",  # dense LU of the 90 x 90 Newton matrix: the
                # default QR costs a quarter of the compiled integration
            }
            grid = list(np.linspace(0.0, duration_s, samples))
            dae = self.equations.dae if function is None else function
            return ca.integrator("drillstring", "idas", dae, 0.0, grid, opts)

        key = (duration_s, samples, rtol, atol, max_steps, function is not None)
        return self.integrators.get_or_put(key, make, integrator_bytes), function is not None


def _operation(layout: Layout, eq: Equations, p: np.ndarray) -> dict[str, np.ndarray]:
    """The operating values among the packed data of `eq` at parameters p."""
    values = unpack(layout, p)
    return {k: np.asarray(values[k]) for k in eq.data_names if k in values}


def integrator_bytes(integrator: ca.Function) -> int:
    """Estimated memory of an integrator, bytes: 8 per output nonzero (CasADi keeps each
    output pattern's row indices: a resident 46 MB, 8.5 B per nonzero, for 60 s of the
    reference case at 1 kHz; its serialized form is twice that and takes 0.6 s) and 1 MiB
    for IDAS and its residual (0.6-2 MB resident for short grids)."""
    return MIB + 8 * sum(integrator.nnz_out(i) for i in range(integrator.n_out()))


def model_bytes(model: BuiltModel) -> int:
    """Estimated memory of a built model, bytes: 100 per instruction of its Ritz SX
    function, most of the model (the serialized Functions of the five example cases are
    96-102% of it, 42-51 MB; serializing them would take 0.4 s, 40% of a build)."""
    return 100 * model.reducer.ritz.n_instructions()


def resolution_of(case, layout: Layout) -> Resolution:
    """Mode counts of the case, over a Ritz space at least twice the lateral mode count. In
    an inclined hole a lateral correction mode for the static sag under gravity, and for
    every span that may rest on the wall (model.resting) the window correction modes
    (model.reduction.window_loads) in the place of eigenmodes, down to half the lateral
    mode count, over at least RESTING_BUBBLES per span (docs/directional.md)."""
    sim = case.simulation
    spans = layout.span_count
    resting = layout.window_spans
    lateral = max(math.ceil(sim.lateral_modes / 2), sim.lateral_modes - WINDOW_MODES * len(resting))
    bubbles = max(
        RESTING_BUBBLES if resting else 8, math.ceil((2 * sim.lateral_modes - spans - 1) / spans)
    )
    return Resolution(
        axial_modes=sim.axial_modes,
        lateral_modes=lateral,
        bubbles=bubbles,
        gauss_order=bubbles + 4,
        gravity_mode=case.wellbore.inclination_deg > 0,
    )


class ModelCache:
    """Built models keyed on their structure (the frozen Layout and Resolution), LRU by
    count and estimated bytes (`model_bytes`); each model's integrators likewise, per
    model (`integrator_bytes`). At most about model_bytes + models x integrator_bytes.
    Models compile per ``compile_options`` (None: the environment's, read at the first
    build: model/compile_options.py `options_from_environ`)."""

    def __init__(
        self,
        limits: CacheLimits | None = None,
        compile_options: CompileOptions | None = None,
    ) -> None:
        self.models: LruCache[BuiltModel] = LruCache(0)
        self.compile_options = compile_options
        self.limit(CacheLimits() if limits is None else limits)

    def limit(self, limits: CacheLimits) -> None:
        """New limits, for the models kept and those built from now on."""
        self.limits = limits
        self.models.limit(limits.models, limits.model_bytes)
        for model in self.models.values():
            model.integrators.limit(limits.integrators, limits.integrator_bytes)

    def options(self) -> CompileOptions:
        """How the models built from now on compile."""
        if self.compile_options is None:
            self.compile_options = options_from_environ()
        return self.compile_options

    def get(self, layout: Layout, resolution: Resolution) -> BuiltModel:
        """The built model of a structure, built if it is not kept."""
        return self.models.get_or_put(
            (layout, resolution),
            lambda: _build(layout, resolution, self.limits, self.options()),
            model_bytes,
        )

    def clear(self) -> None:
        self.models.clear()


_BUILT = ModelCache()  # this process's


def limit_caches(limits: CacheLimits) -> None:
    """Bound this process's built models and their integrators (the service's settings)."""
    _BUILT.limit(limits)


def compile_models(options: CompileOptions) -> None:
    """How this process's models built from now on compile (the service's settings, or the
    CLI's environment); a process that never calls it reads its environment."""
    _BUILT.compile_options = options


def process_settings() -> tuple[CacheLimits, CompileOptions]:
    """This process's cache limits and compile options, for a child to run alike
    (`limit_caches`, `compile_models`: `worker_initializer`)."""
    return _BUILT.limits, _BUILT.options()


def start_worker(limits: CacheLimits, options: CompileOptions) -> None:
    """Set up a worker process to build its models with ``limits`` and ``options``."""
    limit_caches(limits)
    compile_models(options)


def worker_initializer() -> Callable[[], None]:
    """The set-up of a pool's worker process (sweeps/executors.py's LocalPool), picklable:
    it builds models as this process does now, with its cache limits and compile options."""
    return partial(start_worker, *process_settings())


def built_model(case) -> BuiltModel:
    """The built model of a case's structure, built on first use and then reused."""
    layout = build_layout(case)
    return _BUILT.get(layout, resolution_of(case, layout))


def case_parameters(case, model: BuiltModel) -> np.ndarray:
    return pack(model.layout, case_values(case, model.layout))


def _integrator_cache(limits: CacheLimits) -> LruCache[ca.Function]:
    return LruCache(limits.integrators, limits.integrator_bytes)


def _build(
    layout: Layout,
    resolution: Resolution,
    limits: CacheLimits | None = None,
    compile_options: CompileOptions | None = None,
) -> BuiltModel:
    reducer = build_reducer(layout, resolution)
    shapes = {
        reducer.reduce.name_out(i): reducer.reduce.size_out(i)
        for i in range(reducer.reduce.n_out())
    }
    return BuiltModel(
        layout,
        resolution,
        reducer,
        build_equations(layout, shapes, resolution.nonlinear_order),
        _integrator_cache(CacheLimits() if limits is None else limits),
        _BUILT.options() if compile_options is None else compile_options,
    )

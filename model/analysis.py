"""The model's public analyses: `modes` (frequencies, shapes) and `simulate` (response)."""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from threadpoolctl import threadpool_limits

from documents.heights import boundaries, height
from documents.loading import CaseError
from documents.results.simulation import ModeShapes, ModesResult, SimulationResult, StaticState
from model import outputs, series
from model.build import BuiltModel, built_model, case_parameters
from model.parameters import station_contact, unpack
from model.simulate import initial_state, integrate
from model.stability import critical_weight_on_bit
from model.static import (
    Equilibrium,
    modal_state,
    solve_static,
    static_state,
    station_heights,
    station_state,
)
from model.windows import place_windows


def check_buckling(case, model: BuiltModel | None = None, p=None) -> float:
    """The critical weight on bit (N) of the case's BHA; CaseError if its WOB reaches it."""
    model = built_model(case) if model is None else model
    p = case_parameters(case, model) if p is None else p
    critical = critical_weight_on_bit(model, p)
    wob = case.operation.weight_on_bit_n
    if wob >= critical:
        raise CaseError.at(
            ("operation", "weight_on_bit_n"),
            f"{wob / 1e3:.1f} kN buckles the BHA (critical weight on bit {critical / 1e3:.1f} kN)",
            "buckling",
        )
    return critical


@dataclass(frozen=True)
class _Prepared:
    """A case made ready: built model, parameters, data, reduced model, static state."""

    model: BuiltModel
    p: np.ndarray
    data: np.ndarray
    reduced: dict
    critical_wob_n: float
    equilibrium: Equilibrium
    resting_force_n: np.ndarray  # the static Hertz force of every station, N
    static: StaticState
    stats: dict


def _prepare(case) -> _Prepared:
    """Build, reduce, find the static state; rejects a buckling WOB (CaseError) and a
    static state that cannot be found (StaticStateError)."""
    start = time.perf_counter()
    model = built_model(case)
    built = time.perf_counter()
    p = case_parameters(case, model)
    critical = check_buckling(case, model, p)
    guesses = model.reducer.guesses(p)  # the same for p with its windows placed
    p, resting = place_windows(case, model, p, guesses)
    data, reduced = model.data(p, guesses)
    reduced_at = time.perf_counter()
    guess = None if resting is None else modal_state(model.equations, reduced, resting)
    equilibrium = solve_static(model, data, case.wellbore.inclination_deg, guess)
    stats = {
        "build_s": built - start,
        "reduce_s": reduced_at - built,
        "static_s": time.perf_counter() - reduced_at,
    }
    stations = station_state(model, p, equilibrium.q, reduced)
    outputs_at = time.perf_counter()
    static = static_state(model, p, data, reduced, equilibrium, stations)
    stats["static_outputs_s"] = time.perf_counter() - outputs_at  # the bit tilt: model.tilt
    return _Prepared(model, p, data, reduced, critical, equilibrium, stations[1], static, stats)


def _vard_hz(case) -> float | None:
    tools = [c for c in case.string if c.kind == "vard_tool"]
    return tools[0].frequency_hz if tools and tools[0].force_amplitude_n > 0 else None


def _mode_counts(model: BuiltModel) -> dict:
    eq = model.equations
    return {
        "axial_modes": model.resolution.axial_modes,
        "axial_correction_modes": eq.axial_count - model.resolution.axial_modes,
        "lateral_modes_per_plane": eq.lateral_count,
        "generalized_coordinates": eq.coordinate_count,
    }


def _normalised(columns: np.ndarray) -> list[list[float]]:
    """Each column scaled to a largest magnitude of 1, to 6 decimals (a drawing's precision)."""
    scale = np.abs(columns).max(axis=0)
    return np.round(columns / np.where(scale > 0, scale, 1), 6).T.tolist()


def mode_shapes(model: BuiltModel, p: np.ndarray, reduced: dict) -> ModeShapes:
    """Lateral shapes at the supports and stations; axial shapes at the bar nodes."""
    lay = model.layout
    lengths = np.asarray(unpack(lay, p)["lengths_m"], dtype=float)
    bounds = boundaries(lengths)
    supports = reduced["support_heights_m"].ravel()
    st_heights = station_heights(model, p)
    shapes = reduced["lateral_station_shapes"].T  # stations x modes
    heights = np.concatenate([supports, st_heights])
    values = np.vstack([np.zeros((len(supports), shapes.shape[1])), shapes])
    order = np.argsort(heights)
    node_h = np.zeros(lay.axial_dofs)
    for e in lay.axial_elements:
        node_h[e.left] = height(lengths, bounds, e.component, e.index / e.count)
    axial = reduced["axial_basis"][:, : model.resolution.axial_modes]
    return ModeShapes(
        lateral_heights_m=heights[order].tolist(),
        lateral=_normalised(values[order]),
        axial_heights_m=node_h.tolist(),
        axial=_normalised(axial),
    )


def run_modes(case) -> ModesResult:
    """Natural frequencies, critical WOB, resonance margins and mode shapes of a case."""
    ready = _prepare(case)
    model = ready.model
    freqs = outputs.natural_frequencies(model.equations, ready.data, ready.equilibrium.q)
    res = outputs.resonance(freqs, case.resonance, case.operation.rotary_speed_rpm, _vard_hz(case))
    return ModesResult(
        success=True,
        status="ok",
        message="modes computed",
        case=case.name,
        natural_frequencies_hz=freqs,
        critical_weight_on_bit_n=ready.critical_wob_n,
        static=ready.static,
        resonance=res,
        mode_shapes=mode_shapes(model, ready.p, ready.reduced),
        stats={**ready.stats, **_mode_counts(model)},
    )


def run_simulation(case, with_series: bool = False, detail: bool = True):
    """Simulate a case; returns (SimulationResult, full-rate series dict or None).

    `detail=False` is the summary a sweep point keeps: no spectral peaks, report series or
    mode shapes (empty), a third of the cost beyond the integration.

    The integration runs on one BLAS thread: a response with wellbore impacts is chaotic,
    and a summation order that changes with the thread count moves its severity by
    percents, so every process (CLI, service, optimizer and sweep workers) must agree.
    """
    ready = _prepare(case)
    model, p, data, reduced, stats = ready.model, ready.p, ready.data, ready.reduced, ready.stats
    sim, eq = case.simulation, model.equations
    x0 = initial_state(model, p, reduced)
    x0[: eq.coordinate_count] += ready.equilibrium.q  # from the static state
    with threadpool_limits(limits=1):
        traj, _, _ = integrate(
            model,
            p,
            sim.duration_s,
            sim.output_sample_rate_hz,
            sim.relative_tolerance,
            sim.absolute_tolerance,
            x0=x0,
            max_steps=sim.max_steps_per_sample,
            prepared=(data, reduced),
        )
    freqs = outputs.natural_frequencies(eq, data, ready.equilibrium.q)
    vard_hz = _vard_hz(case)
    start = sim.analysis_start_s
    supports = reduced["support_heights_m"].ravel()
    k_rock = case.wellbore.formation_axial_stiffness_n_m
    response: dict = {
        "spectral_peaks_hz": {},
        "contact": [],
        "contact_severity_n": None,
        "vibration_severity_n": None,
        "bit_force": None,
        "series": None,
    }  # no response figures from a failed integration
    obs = None
    if traj.success:
        obs = outputs.observe(eq, traj.q, reduced, *station_contact(model.layout, p))
        contact = outputs.contact_statistics(
            eq, traj.time_s, obs, supports, start, ready.resting_force_n
        )
        response = {
            "spectral_peaks_hz": outputs.spectral_peaks(eq, traj.time_s, traj.q, start)
            if detail
            else {},
            "contact": contact,
            "contact_severity_n": float(sum(c.mean_force_n for c in contact)),
            "vibration_severity_n": float(sum(c.vibration_severity_n for c in contact)),
            "bit_force": outputs.bit_force(
                traj.time_s, obs["bit"], k_rock, case.operation.weight_on_bit_n, vard_hz, start
            ),
            "series": series.report_series(
                eq,
                traj,
                obs,
                k_rock,
                reduced["lateral_station_shapes"],
                station_heights(model, p),
                len(supports) - 1,
                start,
            )
            if detail
            else None,
        }
    result = SimulationResult(
        success=traj.success,
        status="ok" if traj.success else "integration_failed",
        message=traj.message,
        case=case.name,
        input=case,
        natural_frequencies_hz=freqs,
        critical_weight_on_bit_n=ready.critical_wob_n,
        static=ready.static,
        mode_shapes=mode_shapes(model, p, reduced)
        if detail
        else ModeShapes(lateral_heights_m=[], lateral=[], axial_heights_m=[], axial=[]),
        **response,
        resonance=outputs.resonance(
            freqs, case.resonance, case.operation.rotary_speed_rpm, vard_hz
        ),
        stats={
            **stats,
            "integrate_s": traj.wall_time_s,
            "compiled": traj.compiled,
            "steps": traj.steps,
            "residual_evaluations": traj.rhs_evaluations,
            "samples": len(traj.time_s),
            **_mode_counts(model),
        },
    )
    full = None
    if with_series and obs is not None:
        full = series.full_series(
            eq, traj, obs, k_rock, reduced["lateral_station_shapes"], len(supports) - 1
        )
    return result, full

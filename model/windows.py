"""Contact windows: stations placed where a span rests on the wall in an inclined hole.

MODEL.md checks contact at stations along every span, enough that the span's largest
deflection is seen. A span resting on the low side is held by the wall over a stretch
(0.6-1 m on the shared case at 30 degrees) that 24 stations per span (1.2 m apart on its
long spans) see as one point: a pin where the wall clamps, which puts the frequencies
about the resting state up to 11 % off and the vibration severity 30 % low. Each span
that may rest (model.resting) has a window of `Layout.window_stations` more stations
whose span fractions are parameters, and 3 lateral correction modes (model.reduction)
that move with them: after a static solve with the regular stations alone, they are
spread evenly over the stretch between the regular stations either side of the resting
ones, and the regular stations there are switched off (k_H = 0), so every point of the
span is seen once. A span that does not rest keeps its window off. The static state, the
transient and the frequencies then all use the same stations.
"""

from __future__ import annotations

import numpy as np

from documents.heights import component_at, support_heights
from model.build import BuiltModel, built_model, case_parameters
from model.parameters import section_hertz_stiffness, unpack
from model.static import solve_static, state_field, station_heights, station_state


def place_windows(
    case, model: BuiltModel, p: np.ndarray, guesses: dict | None = None
) -> tuple[np.ndarray, np.ndarray | None]:
    """p with every resting span's window placed about its static contact (a copy; p as it
    is when the layout has no window), and the static state of the regular stations alone
    as a field (`static.state_field`: the start of the static solve with the windows, whose
    window modes move with them; None without them). `guesses`: the reducer's at p, which
    the placement leaves as they are (the stations change no Ritz stiffness or mass)."""
    lay = model.layout
    if not lay.window_spans:
        return p, None
    data, reduced = model.data(p, guesses)
    equilibrium = solve_static(model, data, case.wellbore.inclination_deg)
    _, force = station_state(model, p, equilibrium.q, reduced)
    heights = station_heights(model, p)
    out = p.copy()
    values = unpack(lay, out)  # views into out
    hertz, clearance, xi = (
        values[k] for k in ("hertz_stiffness_n_m1_5", "station_clearance_m", "window_xi")
    )
    lengths = np.asarray(values["lengths_m"], dtype=float)
    supports = np.array(support_heights(lay.stabilizers, lengths), dtype=float)
    count, regular = lay.window_stations, len(lay.stations)
    span_of = lay.station_span[:regular]
    for w, j in enumerate(lay.window_spans):
        mine = np.flatnonzero(span_of == j)
        resting = mine[force[mine] > 0]
        if resting.size == 0:
            continue
        low, high = _window(heights[mine], heights[resting], supports[j], supports[j + 1])
        hertz[mine[(heights[mine] >= low) & (heights[mine] <= high)]] = 0.0
        at = low + (high - low) * (np.arange(count) + 0.5) / count
        components = [component_at(lengths, s) for s in at]
        window = slice(regular + w * count, regular + (w + 1) * count)
        hertz[window] = [
            0.0
            if lay.sections[c].kind in ("bit", "stabilizer")
            else section_hertz_stiffness(case.wellbore, lay, c)
            for c in components
        ]
        clearance[window] = [
            (lay.hole_diameter_m - lay.sections[c].outer_diameter_m) / 2 for c in components
        ]
        xi[w * count : (w + 1) * count] = (at - supports[j]) / (supports[j + 1] - supports[j])
    return out, state_field(model.equations, reduced, equilibrium.q)


def _window(span_stations, resting, bottom: float, top: float) -> tuple[float, float]:
    """The stretch (m) from the regular station below the lowest resting one to the one
    above the highest (the span's supports where there is none)."""
    below = span_stations[span_stations < resting.min()]
    above = span_stations[span_stations > resting.max()]
    return (below.max() if below.size else bottom, above.min() if above.size else top)


def placed_case_parameters(case, model: BuiltModel | None = None) -> np.ndarray:
    """The parameters of a case for `model`, its windows placed by that model (default: the
    case's own; the same parameter layout as any model of the structure at another mode
    count). Another model of the same components takes the case in its own layout: a
    window where that model has one (model.resting's spans follow the operating values)."""
    model = built_model(case) if model is None else model
    return place_windows(case, model, case_parameters(case, model))[0]

"""String layout: sections, spans, quadrature points, contact stations and axial elements.

The layout is the *structure* of a case: component kinds and sections, counts of elements,
quadrature points and stations. Component lengths stay symbolic (CasADi), so one built model
serves every stabilizer placement of the same structure. Every point of the layout is a
(component, fraction) pair: its height above the bit is `s = b_c + f * L_c`.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from documents.heights import boundaries, height
from model.resting import spans_that_may_rest

G = 9.81  # m/s2
STEEL_POISSON = 0.3
AXIAL_ELEMENT_BHA_M = 0.5  # axial bar element length inside the lateral domain, m
AXIAL_ELEMENT_STRING_M = 4.0  # axial bar element length above it, m


@dataclass(frozen=True)
class Section:
    """Constant properties of one component (SI)."""

    kind: str
    outer_diameter_m: float
    inner_diameter_m: float
    youngs_modulus_pa: float
    density_kg_m3: float
    mass_eccentricity_m: float

    @property
    def steel_area_m2(self) -> float:
        return math.pi / 4 * (self.outer_diameter_m**2 - self.inner_diameter_m**2)

    @property
    def inertia_m4(self) -> float:
        return math.pi / 64 * (self.outer_diameter_m**4 - self.inner_diameter_m**4)

    @property
    def inner_area_m2(self) -> float:
        return math.pi / 4 * self.inner_diameter_m**2

    @property
    def outer_area_m2(self) -> float:
        return math.pi / 4 * self.outer_diameter_m**2

    @property
    def axial_stiffness_n(self) -> float:
        """EA, N."""
        return self.youngs_modulus_pa * self.steel_area_m2

    @property
    def bending_stiffness_n_m2(self) -> float:
        """EI, N m2."""
        return self.youngs_modulus_pa * self.inertia_m4

    @property
    def axial_mass_kg_m(self) -> float:
        return self.density_kg_m3 * self.steel_area_m2

    def lateral_mass_kg_m(self, mud_density, added_mass_coefficient):
        """Steel, mud inside and added mud mass outside, kg/m (MODEL.md)."""
        return (
            self.density_kg_m3 * self.steel_area_m2
            + mud_density * self.inner_area_m2
            + added_mass_coefficient * mud_density * self.outer_area_m2
        )

    def buoyed_weight_n_m(self, mud_density):
        """(rho_s - rho_m) g A_s, N/m."""
        return (self.density_kg_m3 - mud_density) * G * self.steel_area_m2


@dataclass(frozen=True)
class Segment:
    """The part [f0, f1] of component `component` lying in one span."""

    component: int
    f0: float
    f1: float


@dataclass(frozen=True)
class Station:
    """A contact check point: span, component, fraction, radial clearance (m)."""

    span: int
    component: int
    fraction: float
    clearance_m: float


@dataclass(frozen=True)
class AxialElement:
    """Bar element k of n in component `component`, between axial dofs left/right (-1: fixed)."""

    component: int
    index: int
    count: int
    left: int
    right: int


@dataclass(frozen=True)
class Layout:
    """Structure of a case; lengths enter the built model as parameters."""

    sections: tuple[Section, ...]
    hole_diameter_m: float
    stabilizers: tuple[int, ...]
    shock_sub: int | None
    vard_tool: int | None
    spans: tuple[tuple[Segment, ...], ...]
    stations: tuple[Station, ...]
    window_stations: int  # per window, placed about its span's static wall contact
    window_spans: tuple[int, ...]  # the spans with a window: those that may rest (model.resting)
    axial_elements: tuple[AxialElement, ...]
    axial_dofs: int
    shock_sub_dofs: tuple[int, int] | None  # (lower, upper) dof of the series spring

    @property
    def span_count(self) -> int:
        return len(self.spans)

    @property
    def station_count(self) -> int:
        """The regular stations, then every window's stations."""
        return len(self.stations) + len(self.window_spans) * self.window_stations

    @property
    def station_span(self) -> np.ndarray:
        """The span of every station (regular, then window)."""
        regular = np.array([st.span for st in self.stations], dtype=int)
        windows = np.repeat(np.array(self.window_spans, dtype=int), self.window_stations)
        return np.concatenate([regular, windows])


def _spans(stabilizers: list[int]) -> tuple[tuple[Segment, ...], ...]:
    spans = []
    lower = None  # component index of the stabilizer below, None for the bit
    for stab in stabilizers:
        segs = []
        if lower is None:
            segs += [Segment(c, 0.0, 1.0) for c in range(0, stab)]
        else:
            segs.append(Segment(lower, 0.5, 1.0))
            segs += [Segment(c, 0.0, 1.0) for c in range(lower + 1, stab)]
        segs.append(Segment(stab, 0.0, 0.5))
        spans.append(tuple(segs))
        lower = stab
    return tuple(spans)


def _stations(spans, sections, lengths, hole, per_span: int) -> tuple[Station, ...]:
    """Contact stations on every component of a span but the bit and the stabilizers."""
    stations = []
    for j, segs in enumerate(spans):
        touchable = [s for s in segs if sections[s.component].kind not in ("bit", "stabilizer")]
        seg_len = [(s.f1 - s.f0) * lengths[s.component] for s in touchable]
        total = sum(seg_len)
        counts = [max(1, round(per_span * ln / total)) for ln in seg_len] if total > 0 else []
        for seg, n in zip(touchable, counts, strict=True):
            clearance = (hole - sections[seg.component].outer_diameter_m) / 2
            for i in range(n):
                f = seg.f0 + (seg.f1 - seg.f0) * (i + 0.5) / n
                stations.append(Station(j, seg.component, f, clearance))
    return tuple(stations)


def _axial_elements(lengths, top_support: float, shock_sub):
    """Bar elements from the bit up; a double dof at the shock-sub centre; top dof fixed."""
    elements = []
    dof = 0
    shock_dofs = None
    bottoms = boundaries(np.asarray(lengths))[:-1]
    for c, (length, s0) in enumerate(zip(lengths, bottoms, strict=True)):
        target = AXIAL_ELEMENT_BHA_M if s0 < top_support else AXIAL_ELEMENT_STRING_M
        n = max(2, 2 * math.ceil(length / target / 2))  # even: the centre is a node
        for k in range(n):
            left = dof
            if c == shock_sub and k == n // 2:
                shock_dofs = (dof, dof + 1)
                dof += 1
                left = dof
            dof += 1
            elements.append(AxialElement(c, k, n, left, dof))
    last = elements[-1]
    elements[-1] = AxialElement(last.component, last.index, last.count, last.left, -1)
    return tuple(elements), dof, shock_dofs  # dof count: the top node is not a dof


def axial_dof_at(layout: Layout, component: int, fraction: float) -> int:
    """The axial dof of the node at (component, fraction); fraction must fall on a node."""
    for e in layout.axial_elements:
        if e.component == component and abs(e.index / e.count - fraction) < 1e-12:
            return e.left
    raise ValueError(f"no axial node at component {component} fraction {fraction}")


def quadrature_points(layout: Layout, order: int) -> list[tuple[int, int, float, float]]:
    """Gauss points of the lateral domain: (span, component, fraction, weight / L_c).

    `order` points per segment; sections are constant within a segment, so the
    integrals of polynomial mode shapes are exact up to degree 2 * order - 1.
    """
    t, w = np.polynomial.legendre.leggauss(order)
    t, w = (t + 1) / 2, w / 2
    points = []
    for j, segs in enumerate(layout.spans):
        for seg in segs:
            width = seg.f1 - seg.f0
            points += [
                (j, seg.component, seg.f0 + width * ti, width * wi)
                for ti, wi in zip(t, w, strict=True)
            ]
    return points


def build_layout(case) -> Layout:
    """Layout of a validated case (documents.case.Case)."""
    comps = case.string
    sections = tuple(
        Section(
            c.kind,
            c.outer_diameter_m,
            c.inner_diameter_m,
            c.youngs_modulus_pa,
            c.density_kg_m3,
            c.mass_eccentricity_m,
        )
        for c in comps
    )
    lengths = tuple(c.length_m for c in comps)
    kinds = [c.kind for c in comps]
    stabilizers = tuple(i for i, k in enumerate(kinds) if k == "stabilizer")
    shock_sub = kinds.index("shock_sub") if "shock_sub" in kinds else None
    vard = kinds.index("vard_tool") if "vard_tool" in kinds else None
    hole = case.wellbore.hole_diameter_m
    spans = _spans(list(stabilizers))
    stations = _stations(spans, sections, lengths, hole, case.simulation.contact_stations_per_span)
    top = float(height(lengths, boundaries(np.asarray(lengths)), stabilizers[-1], 0.5))
    elements, ndof, shock_dofs = _axial_elements(lengths, top, shock_sub)
    layout = Layout(
        sections=sections,
        hole_diameter_m=hole,
        stabilizers=stabilizers,
        shock_sub=shock_sub,
        vard_tool=vard,
        spans=spans,
        stations=stations,
        window_stations=case.contact_window_stations,
        window_spans=(),
        axial_elements=elements,
        axial_dofs=ndof,
        shock_sub_dofs=shock_dofs,
    )
    if layout.window_stations == 0:
        return layout
    return dataclasses.replace(layout, window_spans=spans_that_may_rest(case, layout))

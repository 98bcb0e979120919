"""The report's tables as plain data: caption, column heads, rows of text, flagged rows."""

from __future__ import annotations

from dataclasses import dataclass, field

from documents.results.simulation import ResonanceMargin
from reports.source import Run, Source, components, design_values
from reports.units import axis_label, kind_name, label, number, percent, scale, shown

COMPONENT_FIELDS = ("length_m", "outer_diameter_m", "inner_diameter_m", "mass_eccentricity_m")
KIND_FIELDS = {
    "stabilizer": ("blade_diameter_m",),
    "vard_tool": ("force_amplitude_n", "frequency_hz"),
    "shock_sub": ("axial_stiffness_n_m", "axial_damping_n_s_m"),
}


@dataclass(frozen=True)
class Table:
    """One table; `flagged` holds the indices of rows to highlight (an unmet margin)."""

    id: str
    caption: str
    head: tuple[str, ...]
    rows: list[tuple[str, ...]]
    flagged: frozenset[int] = field(default_factory=frozenset)


def settings_table(table_id: str, caption: str, section: dict, units: str = "si") -> Table:
    """A section of the case (wellbore, operation, ...) as quantity / value rows."""
    rows = [(label(k), shown(k, v, units)) for k, v in section.items()]
    return Table(table_id, caption, ("quantity", "value"), rows)


def case_settings_tables(case: dict, units: str = "si") -> list[Table]:
    """The case's wellbore, operating point, and simulation and resonance settings."""
    settings = {**case.get("simulation", {}), **case.get("resonance", {})}
    return [
        settings_table("tab-wellbore", "Wellbore, mud and formation", case["wellbore"], units),
        settings_table("tab-operation", "Operating point", case["operation"], units),
        settings_table("tab-settings", "Simulation and resonance settings", settings, units),
    ]


def components_table(table_id: str, caption: str, case: dict, units: str = "si") -> Table:
    """The string from the bit up: kind, heights, sizes and the kind's own fields."""
    rows = []
    for comp in components(case):
        doc = comp.doc
        extra = [
            f"{label(k)} {shown(k, doc[k], units)}"
            for k in KIND_FIELDS.get(comp.kind, ())
            if k in doc
        ]
        rows.append(
            (
                str(comp.index),
                kind_name(comp.kind),
                f"{comp.bottom_m:.2f}–{comp.top_m:.2f}",
                *(shown(k, doc.get(k), units) if k in doc else "–" for k in COMPONENT_FIELDS),
                "; ".join(extra),
            )
        )
    head = ("#", "kind", "from–to (m above bit)", "length", "outer diameter", "inner diameter")
    return Table(table_id, caption, (*head, "mass eccentricity", "details"), rows)


def design_table(opt: dict, units: str = "si") -> Table:
    """Each design variable: baseline, optimized and the change."""
    base = design_values(opt.get("baseline_design") or {})
    rows = []
    for key, (name, value, unit_key) in design_values(opt["design"]).items():
        before = base[key][1] if key in base else None
        change = "–"
        if before is not None:
            sign = "+" if value >= before else ""
            change = sign + shown(unit_key, value - before, units)
            if before != 0:
                change += f" ({sign}{percent((value - before) / before)})"
        was = "–" if before is None else shown(unit_key, before, units)
        rows.append((name, was, shown(unit_key, value, units), change))
    return Table(
        "tab-design",
        "Design changes: the optimizer's variables at the baseline and at the optimized design",
        ("variable", "baseline", "optimized", "change"),
        rows,
    )


def frequencies_table(source: Source) -> Table:
    """Natural frequencies (Hz) of the modes the resonance check holds clear, per run."""
    runs = source.runs
    rows, keys = [], []
    for family in ("axial", "lateral"):
        count = max(len(r.checked_modes()[family]) for r in runs)
        keys += [(family, i) for i in range(count)]
    for family, i in keys:
        rows.append((f"{family} {i + 1}", *(number(r.natural_hz(family, i + 1)) for r in runs)))
    head = ("mode", *(f"{r.label} f_n (Hz)" for r in runs))
    planes = (
        "numbered as the resonance check numbers them; in the inclined hole the planes differ"
        if source.inclined
        else "both planes alike"
    )
    return Table(
        "tab-frequencies",
        f"Natural frequencies of the checked modes (lateral: one per mode; {planes})",
        head,
        rows,
    )


def margins_table(source: Source) -> Table:
    """Every resonance margin of the simulation(s), unmet ones flagged."""
    runs = source.runs
    keyed = [{(m.mode_words, m.excitation.words): m for m in r.margins} for r in runs]
    order = list(dict.fromkeys(k for d in keyed for k in d))
    rows, flagged = [], set()
    for i, key in enumerate(order):
        cells: list[str] = [key[0], key[1]]
        for d in keyed:
            m = d.get(key)
            if m is None:
                cells += ["–"] * 4
                continue
            cells += [
                number(m.natural_frequency_hz),
                number(m.excitation_frequency_hz),
                percent(m.margin),
                "met" if m.satisfied else "NOT MET",
            ]
        if any(d.get(key) and not d[key].satisfied for d in keyed[-1:]):
            flagged.add(i)
        rows.append(tuple(cells))
    head = ["mode", "excitation"]
    for r in runs:
        prefix = f"{r.label} " if len(runs) > 1 else ""
        head += [f"{prefix}f_n (Hz)", f"{prefix}f_e (Hz)", f"{prefix}margin", prefix + "status"]
    required = runs[-1].required_margin
    return Table(
        "tab-margins",
        f"Resonance margins |f_n − f_e| / f_n (2 f_n for VARD against twice a lateral "
        f"frequency) of the case's settings, required {percent(required)}; unmet ones marked",
        tuple(head),
        rows,
        frozenset(flagged),
    )


def request_margins_table(margins: tuple[ResonanceMargin, ...]) -> Table:
    """The optimizer's margins (its request's constraints) at the chosen design."""
    rows, flagged = [], set()
    for i, m in enumerate(margins):
        rows.append(
            (
                m.mode_words,
                m.excitation.words,
                number(m.natural_frequency_hz),
                percent(m.margin),
                percent(m.required),
                "met" if m.satisfied else "NOT MET",
            )
        )
        if not m.satisfied:
            flagged.add(i)
    return Table(
        "tab-request-margins",
        "Resonance margins of the optimize request (its constraints) at the optimized design",
        ("mode", "excitation", "f_n (Hz)", "margin", "required", "status"),
        rows,
        frozenset(flagged),
    )


def contact_table(run: Run, table_id: str) -> Table:
    """Wellbore contact of each span over the analysis window; in an inclined hole also its
    resting (static) force and vibration severity (the window mean of |F - F_static|)."""
    rows, inclined = [], run.inclined
    for c in run.contact:
        clearance = c.get("clearance_m")
        split = (number(c.get("static_force_n")), number(c.get("vibration_severity_n")))
        rows.append(
            (
                str(c["span"]),
                f"{c['bottom_m']:.2f}–{c['top_m']:.2f}",
                "–" if clearance is None else number(1e3 * clearance),
                number(
                    None
                    if c["max_radial_displacement_m"] is None
                    else 1e3 * c["max_radial_displacement_m"]
                ),
                percent(c["contact_time_fraction"]),
                str(c["impact_count"]),
                number(c["mean_force_n"]),
                number(c["peak_force_n"]),
                number(c["impulse_n_s"]),
            )
            + (split if inclined else ())
        )
    caption = f"{run.label.capitalize()}: wellbore contact of each span over the analysis window"
    if inclined:
        caption += "; resting force: the static Hertz force, vibration severity: the window "
        caption += "mean of |F − F_static|"
    return Table(
        table_id,
        caption,
        (
            "span",
            "from–to (m)",
            "clearance (mm)",
            "largest radial displacement (mm)",
            "time in contact",
            "impacts",
            "mean force (N)",
            "peak force (N)",
            "impulse (N s)",
        )
        + (("resting force (N)", "vibration severity (N)") if inclined else ()),
        rows,
    )


def _in(key: str, value) -> str:
    """A field's value in its display unit, the unit in the column head ('–' for none)."""
    return "–" if value is None else number(float(value) * scale(key))


def static_table(run: Run, table_id: str) -> Table:
    """The static state from the bit up: each support's side force, then the span above it
    with its largest sag and resting wall force."""
    static = run.static
    supports, spans = static["supports"], {s["span"]: s for s in static["spans"]}
    rows = []
    for i, support in enumerate(supports):
        name = "bit" if i == 0 else f"stabilizer {i - 1}"
        force = _in("side_force_n", support["side_force_n"])
        rows.append((name, f"{support['height_m']:.2f}", force, "–", "–"))
        if i in spans and i + 1 < len(supports):
            where = f"{support['height_m']:.2f}–{supports[i + 1]['height_m']:.2f}"
            sag = _in("max_sag_m", spans[i]["max_sag_m"])
            resting = _in("resting_wall_force_n", spans[i]["resting_wall_force_n"])
            rows.append((f"span {i}", where, "–", sag, resting))
    return Table(
        table_id,
        f"{run.label.capitalize()}: static state in the hole from the bit up (side force on "
        "the wall positive toward the high side; sag toward the low side)",
        (
            "where",
            "height (m above bit)",
            axis_label("side_force_n"),
            axis_label("max_sag_m"),
            axis_label("resting_wall_force_n"),
        ),
        rows,
    )


def static_totals_table(run: Run, table_id: str, units: str = "si") -> Table:
    """The static state of the whole string: inclination, bit tilt, resting force, hook load."""
    keys = ("inclination_deg", "bit_tilt_rad", "resting_wall_force_n", "hook_load_n")
    rows = [(label(k), shown(k, run.static[k], units)) for k in keys]
    rows.append((label("newton_iterations"), number(run.static.get("newton_iterations"))))
    return Table(
        table_id,
        f"{run.label.capitalize()}: static state of the string (resting wall force: all spans)",
        ("quantity", "value"),
        rows,
    )


def stats_table(source: Source) -> Table:
    """Solver statistics of each simulation."""
    keys = list(dict.fromkeys(k for r in source.runs for k in (r.doc.get("stats") or {})))
    rows = []
    for key in keys:
        values = [(r.doc.get("stats") or {}).get(key) for r in source.runs]
        rows.append((label(key), *(shown(key, v) if v is not None else "–" for v in values)))
    for key, words in (("status", "status"), ("message", "message")):
        rows.append((words, *(str(r.doc.get(key, "–")) for r in source.runs)))
    return Table(
        "tab-stats",
        "Simulation solver statistics (model build, reduction, IDAS integration)",
        ("quantity", *(r.label for r in source.runs)),
        rows,
    )


def optimizer_table(opt: dict, units: str = "si") -> Table:
    """The optimizer's outcome: status, objective, IPOPT, wall time, work counters."""
    objective = opt.get("objective") or {}
    rows = [
        ("status", str(opt.get("status"))),
        ("message", str(opt.get("message", ""))),
        ("objective", str(objective.get("minimised", "–"))),
        (
            "surrogate severity at the design",
            shown("contact_severity_n", objective.get("surrogate_n"), units),
        ),
        (
            "full-simulation severity at the design",
            shown("contact_severity_n", objective.get("full_simulation_n"), units),
        ),
        ("IPOPT status (last run on the surrogate)", str(opt.get("ipopt_status", "–"))),
        ("IPOPT iterations (all runs)", number(opt.get("iterations"))),
        ("designs simulated", str(len(opt.get("evaluations") or []))),
        ("wall time", shown("wall_time_s", opt.get("wall_time_s"))),
    ]
    work = opt.get("work") or {}
    rows += [(f"work: {k.replace('_', ' ')}", number(v)) for k, v in work.items()]
    return Table("tab-optimizer", "Optimizer statistics", ("quantity", "value"), rows)


def evaluations_table(opt: dict, units: str = "si") -> Table:
    """Every fully simulated design: where it came from, the surrogate's prediction there
    and the full simulation's severity."""
    rows = []
    for i, e in enumerate(opt.get("evaluations") or []):
        values = design_values(e.get("design") or {}).values()
        design = "; ".join(f"{name} {shown(unit_key, v, units)}" for name, v, unit_key in values)
        rows.append(
            (
                str(i),
                str(e.get("source", "–")),
                design,
                number(e.get("predicted_n")),
                number(e.get("severity_n")),
                number(e.get("objective_n")),
                number(e.get("violation")),
                "yes" if e.get("feasible") else "no",
            )
        )
    return Table(
        "tab-evaluations",
        "Designs simulated by the optimizer: the surrogate's prediction of the objective "
        "before each simulation, the nominal full simulation's contact severity, and the "
        "objective (that severity, or its statistic over the uncertainty sample)",
        (
            "#",
            "source",
            "design",
            "predicted (N)",
            "severity (N)",
            "objective (N)",
            "violation",
            "feasible",
        ),
        rows,
    )

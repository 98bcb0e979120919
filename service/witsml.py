"""WITSML Tubular documents to and from cases: the drill string as planning systems
exchange it.

Reads a WITSML 2.0 `Tubular` (through the Energistics data-object package
energyml-witsml2-0, whose xsdata dataclasses are the published schema) and a 1.4.1.1
`tubulars` document (no maintained package: its `tubularComponent` elements are read by
name); writes WITSML 2.0. Every document is parsed by defusedxml first with DTDs,
entities and external references refused, so no entity expansion, file or network access
can happen; xsdata then reads the same, DTD-free bytes.

A component's kind comes from its WITSML type (bits, stabilizers, `sub-shock`, collars,
heavy-weight and drill pipe), an `other` tool described as an agitator or VARD tool is the
VARD tool, and every tool the model does not have (MWD, jar, motor, crossover, float sub)
is the nearest section kind by its geometry; each such mapping is an import note. What
WITSML has no element for (the VARD force, the shock sub's damping, a mass eccentricity,
the wellbore and the operating point) travels in `extensionNameValue` elements named
`bha:<field>`, which `export` writes and `import_tubular` reads first, so that an exported
case reads back as itself; a tubular without them takes them from a well document.
"""

from __future__ import annotations

import dataclasses
import json
import math
import re
import sys
import typing
import uuid as uuid_module
from dataclasses import dataclass, field
from typing import Any
from xml.etree import ElementTree

import defusedxml
import defusedxml.ElementTree as SafeElementTree
from energyml.eml.v2_1.commonv2 import (
    AbstractObject1,
    Citation,
    ExtensionNameValue,
    ForcePerLengthMeasure,
    ForcePerLengthUom,
    LengthMeasure,
    LengthUom,
    StringMeasure,
)
from energyml.witsml.v2_0 import witsmlv2 as w2
from xsdata.exceptions import ParserError
from xsdata.formats.dataclass.parsers import XmlParser
from xsdata.formats.dataclass.parsers.config import ParserConfig
from xsdata.formats.dataclass.serializers import XmlSerializer
from xsdata.formats.dataclass.serializers.config import SerializerConfig
from xsdata.models.datatype import XmlDateTime

from documents.case import Case
from documents.components import STEEL_DENSITY_KG_M3, STEEL_YOUNGS_MODULUS_PA
from documents.loading import parse_case
from documents.quantities import registry, to_si

WITSML_20 = "http://www.energistics.org/energyml/data/witsmlv2"
WITSML_14 = "http://www.witsml.org/schemas/1series"
EML_21 = "http://www.energistics.org/energyml/data/commonv2"
MAX_BYTES = 5_000_000
PREFIX = "bha:"  # extensionNameValue names carrying case fields
DRILL_PIPE_BORE_RATIO = 0.75  # ID/OD at or above it: drill pipe
HWDP_HOLE_RATIO = 0.5  # OD below this fraction of the hole (and a thick wall): heavy-weight
VARD_WORDS = re.compile(r"agitator|vard|axial (?:oscillation|vibration)|vibration tool", re.I)
MATERIALS = {  # WITSML material -> (Young's modulus Pa, density kg/m^3)
    "steel": (STEEL_YOUNGS_MODULUS_PA, STEEL_DENSITY_KG_M3),
    "steel alloy": (STEEL_YOUNGS_MODULUS_PA, STEEL_DENSITY_KG_M3),
    "chrome alloy": (STEEL_YOUNGS_MODULUS_PA, STEEL_DENSITY_KG_M3),
    "non-magnetic steel": (1.96e11, 8000.0),
    "aluminum": (7.0e10, 2800.0),
    "titanium": (1.1e11, 4500.0),
    "beryllium copper": (1.3e11, 8250.0),
}
EXPORT_TYPES = {
    "bit": "bit PDC fixed cutter",
    "stabilizer": "stabilizer inline",
    "collar": "drill collar",
    "hwdp": "heavy weight drill pipe",
    "drill_pipe": "drill pipe",
    "shock_sub": "sub-shock",
    "vard_tool": "other",
}
CASE_BLOCKS = ("wellbore", "operation", "simulation", "resonance")


def _fields(cls: type) -> list[tuple]:
    """A dataclass's fields as make_dataclass specs, their types resolved in its module."""
    hints = typing.get_type_hints(cls, vars(sys.modules[cls.__module__]))
    specs = []
    for f in dataclasses.fields(cls):
        kw: dict[str, Any] = {"metadata": f.metadata}
        if f.default is not dataclasses.MISSING:
            kw["default"] = f.default
        if f.default_factory is not dataclasses.MISSING:
            kw["default_factory"] = f.default_factory
        specs.append((f.name, hints[f.name], dataclasses.field(**kw)))
    return specs


# energyml-witsml2-0 1.12.0 (the last release that imports: 1.9.0 and 1.10.0 fail on a
# circular import) derives Tubular from GML's empty AbstractObject, not from Energistics'
# (its AbstractObject1: uuid, schemaVersion, Citation, ExtensionNameValue), so a parsed
# Tubular loses those and one cannot be written with them. The published type, rebuilt:
# Energistics' fields first, in the schema's order, then Tubular's.
TubularObject = dataclasses.make_dataclass(
    "Tubular", _fields(AbstractObject1) + _fields(w2.Tubular), namespace={"Meta": w2.Tubular.Meta}
)


class WitsmlError(ValueError):
    """A tubular document that cannot be read as a drill string; one line, for the user."""


@dataclass
class Part:
    """One tubular component as read, in SI units (None where the document has none)."""

    uid: str
    type: str
    sequence: int | None
    description: str
    length_m: float | None
    outer_diameter_m: float | None
    inner_diameter_m: float | None
    blade_diameter_m: float | None = None
    mass_per_length_kg_m: float | None = None
    material: str | None = None
    axial_stiffness_n_m: float | None = None
    extensions: dict[str, str] = field(default_factory=dict)


@dataclass
class Tubular:
    """A tubular document as read: its parts in document order and its own fields."""

    version: str
    name: str
    parts: list[Part]
    hole_diameter_m: float | None
    extensions: dict[str, str]


# ------------------------------------------------------------------------- reading


def _si(value: float | None, uom: Any, unit: str) -> float | None:
    """A WITSML measure in SI `unit`; Energistics writes `lbm`, `.` for a product and
    trailing powers (`lbm/ft`, `N.s/m`, `ft2`)."""
    if value is None:
        return None
    text = uom.value if hasattr(uom, "value") else str(uom or "")
    text = re.sub(r"([A-Za-z])(\d)\b", r"\1**\2", text.replace("lbm", "lb").replace(".", "*"))
    try:
        return float(registry().Quantity(float(value), text).to(unit).magnitude)
    except Exception as exc:  # an unknown or mismatched uom: a user error, said in one line
        raise WitsmlError(f"cannot read {value} {text!r} as {unit}") from exc


def _safe_tree(data: bytes) -> ElementTree.Element:
    """The document's root element; refuses DTDs, entities and external references."""
    if len(data) > MAX_BYTES:
        raise WitsmlError(f"the document is larger than {MAX_BYTES // 1_000_000} MB")
    try:
        return SafeElementTree.fromstring(data, forbid_dtd=True)
    except defusedxml.DefusedXmlException as exc:
        raise WitsmlError(
            f"refused: the document declares a DTD or an entity ({type(exc).__name__})"
        ) from exc
    except ElementTree.ParseError as exc:
        raise WitsmlError(f"not well-formed XML: {exc}") from exc


def _extensions(items) -> dict[str, str]:
    return {
        e.name[len(PREFIX) :]: e.value.value
        for e in items
        if e.name and e.name.startswith(PREFIX) and e.value is not None
    }


def _measure(measure, unit: str) -> float | None:
    """A 2.0 measure element (value and uom) in SI `unit`, None if absent."""
    return None if measure is None else _si(measure.value, measure.uom, unit)


def _read_20(data: bytes) -> Tubular:
    config = ParserConfig(fail_on_unknown_properties=False, fail_on_converter_warnings=True)
    try:
        doc = XmlParser(config=config).from_bytes(data, TubularObject)
    except (ParserError, ValueError, TypeError) as exc:
        raise WitsmlError(f"not a WITSML 2.0 Tubular: {exc}") from exc
    parts = []
    for i, c in enumerate(doc.tubular_component):
        blade = next((s.od_blade_mx for s in c.stabilizer if s.od_blade_mx is not None), None)
        blade = blade if blade is not None else c.od_mx if c.stabilizer else None
        parts.append(
            Part(
                uid=c.uid or f"#{i + 1}",
                type=c.type_tubular_component.value if c.type_tubular_component else "",
                sequence=c.sequence,
                description=c.description or "",
                length_m=_measure(c.len, "m"),
                outer_diameter_m=_measure(c.od, "m"),
                inner_diameter_m=_measure(c.id, "m"),
                blade_diameter_m=_measure(blade, "m"),
                mass_per_length_kg_m=_measure(c.wt_per_len, "kg/m"),
                material=c.type_material.value if c.type_material else None,
                axial_stiffness_n_m=_measure(c.axial_stiffness, "N/m"),
                extensions=_extensions(c.extension_name_value),
            )
        )
    return Tubular(
        version="2.0",
        name=doc.citation.title if doc.citation and doc.citation.title else "",
        parts=parts,
        hole_diameter_m=_measure(doc.dia_hole_assy, "m"),
        extensions=_extensions(doc.extension_name_value),
    )


def _read_14(root: ElementTree.Element) -> Tubular:
    ns = {"w": WITSML_14}
    tubular = root.find("w:tubular", ns)
    if tubular is None:
        raise WitsmlError("a WITSML 1.4.1.1 tubulars document with no tubular")

    def text(node, name):
        found = node.find(f"w:{name}", ns)
        return None if found is None or found.text is None else found.text.strip()

    def measure(node, name, unit):
        found = node.find(f"w:{name}", ns)
        if found is None or not (found.text or "").strip():
            return None
        try:
            value = float(found.text)
        except ValueError as exc:
            raise WitsmlError(f"{name}: {found.text.strip()!r} is not a number") from exc
        return _si(value, found.get("uom"), unit)

    parts = []
    for i, c in enumerate(tubular.findall("w:tubularComponent", ns)):
        stab = c.find("w:stabilizer", ns)
        sequence = text(c, "sequence")
        parts.append(
            Part(
                uid=c.get("uid") or f"#{i + 1}",
                type=text(c, "typeTubularComp") or "",
                sequence=int(sequence) if sequence and sequence.isdigit() else None,
                description=text(c, "description") or "",
                length_m=measure(c, "len", "m"),
                outer_diameter_m=measure(c, "od", "m"),
                inner_diameter_m=measure(c, "id", "m"),
                blade_diameter_m=None if stab is None else measure(stab, "odBladeMx", "m"),
                mass_per_length_kg_m=measure(c, "wtPerLen", "kg/m"),
                material=text(c, "typeMaterial"),
            )
        )
    return Tubular(
        version="1.4.1.1",
        name=text(tubular, "name") or "",
        parts=parts,
        hole_diameter_m=measure(tubular, "diaHoleAssy", "m"),
        extensions={},
    )


def read_tubular(data: bytes) -> Tubular:
    """A WITSML 2.0 Tubular or 1.4.1.1 tubulars document; WitsmlError otherwise."""
    root = _safe_tree(data)
    if root.tag == f"{{{WITSML_20}}}Tubular":
        return _read_20(data)
    if root.tag == f"{{{WITSML_14}}}tubulars":
        return _read_14(root)
    raise WitsmlError(
        f"root element {root.tag} is not a WITSML 2.0 Tubular ({{{WITSML_20}}}Tubular) "
        f"or a 1.4.1.1 tubulars document ({{{WITSML_14}}}tubulars)"
    )


# ------------------------------------------------------------------------- mapping


def _bit_first(parts: list[Part], notes: list[str]) -> list[Part]:
    """The parts from the bit upward: by `sequence` (1 entered the hole first: the bit)
    where every part has one, else by document order with the bit at either end."""
    if parts and all(p.sequence is not None for p in parts):
        notes.append("order: by sequence (1 = the first component in the hole, the bit)")
        return sorted(parts, key=lambda p: p.sequence)
    if parts and parts[-1].type.startswith("bit") and not parts[0].type.startswith("bit"):
        notes.append("order: the document lists the string top first; reversed to bit first")
        return parts[::-1]
    notes.append("order: the document lists the string bit first")
    return parts


def _geometric_kind(part: Part, hole_m: float) -> str:
    """The section kind nearest a tool the model does not have, by its geometry."""
    od, bore = part.outer_diameter_m or 0.0, part.inner_diameter_m or 0.0
    if od > 0 and bore / od >= DRILL_PIPE_BORE_RATIO:
        return "drill_pipe"
    return "hwdp" if od < HWDP_HOLE_RATIO * hole_m else "collar"


def _kind(part: Part, hole_m: float, well: dict) -> tuple[str, str | None]:
    """(kind, note or None) of a part."""
    given = part.extensions.get("kind")
    if given:
        return _value(given), None
    t = part.type.lower()
    if t.startswith("bit"):
        return "bit", None
    if "stabilizer" in t:  # "stabilizer near bit", "non-magnetic stabilizer", ...
        return "stabilizer", None
    if t in ("drill collar", "drill collar short", "non-magnetic collar"):
        return "collar", None
    if t.startswith("heavy weight drill pipe"):
        return "hwdp", None
    if t.startswith("drill pipe"):
        return "drill_pipe", None
    fallback = _geometric_kind(part, hole_m)
    if t == "sub-shock":
        if part.axial_stiffness_n_m or "axial_stiffness_n_m" in well.get("shock_sub", {}):
            return "shock_sub", None
        return (
            fallback,
            f"a shock sub with no axial stiffness: {fallback} (give the well's shock_sub)",
        )
    if t == "other" and VARD_WORDS.search(part.description):
        settings = well.get("vard_tool", {})
        if "force_amplitude_n" in settings and "frequency_hz" in settings:
            return "vard_tool", f"{part.description!r}: the VARD tool (its force: the well's)"
        return fallback, (
            f"{part.description!r}: an axial vibration tool with no force or frequency: "
            f"{fallback} (give the well's vard_tool.force_amplitude_n and frequency_hz)"
        )
    od, bore = part.outer_diameter_m or 0.0, part.inner_diameter_m or 0.0
    ratio = bore / od if od else 0.0
    return fallback, f"no such kind in the model: {fallback} by its geometry (ID/OD {ratio:.2f})"


def _value(text: str) -> Any:
    """An extension value: a number, a JSON list, or the text itself."""
    try:
        return json.loads(text)
    except ValueError:
        return text


def _component(part: Part, kind: str, well: dict, notes: list[str], where: str) -> dict:
    doc: dict[str, Any] = {"kind": kind}
    for name in ("length_m", "outer_diameter_m", "inner_diameter_m"):
        value = getattr(part, name)
        if value is None:
            raise WitsmlError(f"{where}: no {name.split('_m')[0].replace('_', ' ')}")
        doc[name] = value
    if kind == "stabilizer":
        blade = part.blade_diameter_m
        if blade is None:
            raise WitsmlError(f"{where}: a stabilizer with no blade diameter (odBladeMx)")
        doc["blade_diameter_m"] = blade
    if kind == "shock_sub" and part.axial_stiffness_n_m is not None:
        doc["axial_stiffness_n_m"] = part.axial_stiffness_n_m
    if kind in ("shock_sub", "vard_tool"):
        doc.update(well.get(kind, {}))
    material = MATERIALS.get((part.material or "").lower())
    if material is not None:
        doc["youngs_modulus_pa"], doc["density_kg_m3"] = material
    elif part.material:
        notes.append(f"{where}: material {part.material!r} unknown: steel's constants")
    if part.mass_per_length_kg_m is not None:
        area = math.pi / 4 * (doc["outer_diameter_m"] ** 2 - doc["inner_diameter_m"] ** 2)
        doc["density_kg_m3"] = part.mass_per_length_kg_m / area  # tool joints included
    doc.update({k: _value(v) for k, v in part.extensions.items() if k != "kind"})
    return doc


def _blocks(tubular: Tubular) -> dict:
    """The case fields a tubular carries in its extensions (`bha:wellbore.mud_...`)."""
    out: dict[str, Any] = {}
    for key, text in tubular.extensions.items():
        *path, last = key.split(".")
        target = out
        for step in path:
            target = target.setdefault(step, {})
        target[last] = _value(text)
    return out


def import_tubular(data: bytes, well: dict | None = None) -> tuple[Case, list[str]]:
    """The case of a WITSML tubular (and a well document: `wellbore`, `operation`, and
    optionally `simulation`, `resonance`, `name`, `description`, `vard_tool` and
    `shock_sub` settings for those tools), and the import notes. The well document wins
    over what the tubular carries. WitsmlError for a document that is not a drill string;
    CaseError (a field named) for a case that does not validate."""
    well = _checked_well(well or {})
    tubular = read_tubular(data)
    if not tubular.parts:
        raise WitsmlError("the tubular has no tubularComponent")
    notes = [f"WITSML {tubular.version} tubular {tubular.name!r}, {len(tubular.parts)} components"]
    doc = _blocks(tubular)
    for key, value in well.items():
        doc[key] = {**doc.get(key, {}), **value} if isinstance(value, dict) else value
    wellbore = doc.setdefault("wellbore", {})
    if "hole_diameter_m" not in wellbore and tubular.hole_diameter_m is not None:
        wellbore["hole_diameter_m"] = tubular.hole_diameter_m
        notes.append("wellbore.hole_diameter_m: the tubular's diaHoleAssy")
    missing = [b for b in ("wellbore", "operation") if len(doc.get(b, {})) <= (b == "wellbore")]
    if missing:
        raise WitsmlError(
            f"the tubular has no {' or '.join(missing)}: give a well document with "
            f"{', '.join(repr(m) for m in missing)} (bha import --well, or the JSON import's "
            "'well')"
        )
    hole = _hole(wellbore)
    string = []
    for i, part in enumerate(_bit_first(tubular.parts, notes)):
        kind, note = _kind(part, hole, well)
        where = f"string[{i}] (uid {part.uid!r}, {part.type or 'no type'})"
        if note:
            notes.append(f"{where}: {note}")
        string.append(_component(part, kind, well, notes, where))
    doc["string"] = string
    doc.setdefault("name", well.get("name") or tubular.name or "imported tubular")
    doc = {k: v for k, v in doc.items() if k not in ("vard_tool", "shock_sub")}
    return parse_case(doc), notes


WELL_BLOCKS = (*CASE_BLOCKS, "vard_tool", "shock_sub")


def _checked_well(well: dict) -> dict:
    """The well document's shape (its values are checked as the case's fields)."""
    for key, value in well.items():
        if key in WELL_BLOCKS and not isinstance(value, dict):
            raise WitsmlError(f"well.{key}: must be an object of case fields")
        if key in ("name", "description") and not isinstance(value, str):
            raise WitsmlError(f"well.{key}: must be text")
        if key not in (*WELL_BLOCKS, "name", "description"):
            allowed = ", ".join((*WELL_BLOCKS, "name", "description"))
            raise WitsmlError(f"well.{key}: unknown (allowed: {allowed})")
    return dict(well)


def _hole(wellbore: dict) -> float:
    """The hole diameter in m, for the geometric mapping (the well document may give it as
    a quantity; a bad one is refused by the case's own validation, named)."""
    value = wellbore.get("hole_diameter_m")
    if isinstance(value, dict) and {"value", "unit"} <= set(value):
        value = f"{value['value']} {value['unit']}"
    try:
        return float(value) if isinstance(value, int | float) else to_si(str(value), "m")
    except Exception:  # the case's validation says what is wrong with it
        return math.inf


# ------------------------------------------------------------------------- writing


def _extension(name: str, value: Any) -> ExtensionNameValue:
    text = repr(value) if isinstance(value, float) else json.dumps(value)
    return ExtensionNameValue(name=PREFIX + name, value=StringMeasure(value=text))


def _length(value: float) -> LengthMeasure:
    return LengthMeasure(value=value, uom=LengthUom.M)


def export_tubular(case: Case) -> bytes:
    """The case's string as a WITSML 2.0 Tubular (lengths in m, bit first, sequence 1 the
    bit); what WITSML has no element for in `bha:` extensions, so `import_tubular` reads
    the document back to the same case."""
    dumped = case.model_dump(mode="json")
    components = []
    for i, (comp, raw) in enumerate(zip(case.string, dumped["string"], strict=True)):
        ext = [_extension("kind", comp.kind)]
        ext += [
            _extension(k, v)
            for k, v in raw.items()
            if k not in ("kind", "length_m", "outer_diameter_m", "inner_diameter_m")
            and k not in ("blade_diameter_m", "axial_stiffness_n_m")
        ]
        components.append(
            w2.TubularComponent(
                uid=f"c{i + 1}",
                type_tubular_component=w2.TubularComponentType(EXPORT_TYPES[comp.kind]),
                sequence=i + 1,
                description=comp.kind.replace("_", " ")
                + (" (agitator-type axial vibration tool)" if comp.kind == "vard_tool" else ""),
                id=_length(comp.inner_diameter_m),
                od=_length(comp.outer_diameter_m),
                len=_length(comp.length_m),
                axial_stiffness=ForcePerLengthMeasure(
                    value=comp.axial_stiffness_n_m, uom=ForcePerLengthUom.N_M
                )
                if comp.kind == "shock_sub"
                else None,
                stabilizer=[w2.Stabilizer(od_blade_mx=_length(comp.blade_diameter_m))]
                if comp.kind == "stabilizer"
                else [],
                extension_name_value=ext,
            )
        )
    case_ext = [_extension("name", case.name), _extension("description", case.description)]
    for block in CASE_BLOCKS:
        case_ext += [_extension(f"{block}.{k}", v) for k, v in dumped[block].items()]
    tubular = TubularObject(
        uuid=str(uuid_module.uuid5(uuid_module.NAMESPACE_URL, "bha:" + case.name)),
        schema_version="2.0",
        citation=Citation(
            title=case.name,
            originator="bha-design",
            creation=XmlDateTime.from_string("2026-01-01T00:00:00Z"),
            format="bha export",
        ),
        type_tubular_assy=w2.TubularAssembly.DRILLING,
        dia_hole_assy=_length(case.wellbore.hole_diameter_m),
        tubular_component=components,
        extension_name_value=case_ext,
    )
    namespaces = {None: WITSML_20, "eml": EML_21}
    return XmlSerializer(config=SerializerConfig(indent="  ")).render(tubular, namespaces).encode()
